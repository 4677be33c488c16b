;;; The figure's proportions: MAKE-BODY at rest, subdivided twice, measured as an
;;; anthropometrist measures (girths round the convex hull of a horizontal section, heights,
;;; breadths, depths, joint-centre distances) against the ANSUR II male means; every measure
;;; within 3 %.  The table is printed.

(require "body-measures")

(defvar *measures* (body-measure-table :body (make-body)))

(deftest body-measures-cover-the-reference ()
  (is-equal (mapcar #'first *body-reference*) (mapcar #'first *measures*))
  (is-equal 20 (length *measures*))
  ;; the man is his sex's mean: every measure is checked
  (is (every #'fourth *measures*)))

(deftest body-measures-within-3-percent ()
  (let ((off nil))
    (dolist (row *measures*)
      (unless (< (abs (/ (- (second row) (third row)) (third row))) 0.03)
        (push row off)))
    (is-equal nil (nreverse off))
    (is-equal nil (body-measures-off *measures* 0.03))))

(deftest body-measures-off-finds-the-rows-off ()
  ;; the check itself: a row 4 % off is off at 3 %, not at 5 %, and a guide row never is
  (let ((rows '(("a" 104 100 t) ("b" 101 100 t) ("c" 150 100 nil))))
    (is-equal '(("a" 104 100 t)) (body-measures-off rows 0.03))
    (is-equal nil (body-measures-off rows 0.05))))

(deftest the-reference-follows-height-and-mass ()
  ;; lengths scale with the height; with another mass the girths become a guide and the
  ;; volume follows the mass
  (let ((tall (body-reference :height 193.16))
        (heavy (body-reference :mass 110)))
    (is-near (* 1.1 175.6) (second (assoc "stature" tall :test #'string=)) 1d-9)
    (is-near (* 1.1 105.9) (second (assoc "chest girth" tall :test #'string=)) 1d-9)
    (is (third (assoc "chest girth" tall :test #'string=)))
    (is-equal nil (third (assoc "chest girth" heavy :test #'string=)))
    (is (third (assoc "head length" heavy :test #'string=)))
    (is-near (/ 110 *body-density*) (second (assoc "volume L" heavy :test #'string=)) 1d-9)))

(deftest body-measures-are-measured ()
  ;; the measuring itself: a box 10 x 20 x 30 has girth 60 at any height inside it,
  ;; breadth 10, depth 20, and nothing outside it
  (let* ((box (skin (list (plate '((0 0 0) (10 0 0) (10 20 0) (0 20 0)))
                          (plate '((0 0 30) (10 0 30) (10 20 30) (0 20 30))))
                    :caps t))
         (m (measure-mesh box)))
    (let ((s (section-measure m 12.5)))
      (is-near 60 (first s) 1d-9)
      (is-near 10 (second s) 1d-9)
      (is-near 20 (third s) 1d-9))
    (is-equal nil (section-measure m 31))
    (is-near 30 (mesh-extent m 2 (lambda (x y z) (declare (ignore x y z)) t)) 1d-9)
    ;; a hull spans hollows: the L's inner corner (0.2 0.2) is not on it
    (is-near (+ 2.4 (sqrt 1.28))
             (hull-perimeter (convex-hull '((0 0) (1 0) (1 0.2) (0.2 0.2) (0.2 1) (0 1))))
             1d-9)
    (is-equal 5 (length (convex-hull '((0 0) (1 0) (1 0.2) (0.2 0.2) (0.2 1) (0 1)))))
    (is-near (+ 2 (sqrt 2)) (hull-perimeter (convex-hull '((0 0) (1 0) (0.2 0.2) (0 1)))) 1d-9)))

(deftest body-scales-with-height ()
  ;; a shorter figure is the same figure scaled: its girths scale with it
  (let ((k (/ 162.8 175.6)))
    (is-near (* k (section-girth (make-body) 105.7))
             (section-girth (make-body :height 162.8) (* k 105.7)) 1d-6)))

(deftest body-measures-agree-with-the-kernel ()
  ;; the Lisp sections here and the kernel's SECTION-GIRTH / SECTION-EXTENT are two
  ;; implementations of one tape measure; on solids of planar faces (where the kernel's
  ;; fanning of each face about its centroid changes nothing) they agree exactly
  (dolist (solid (list (skin (list (regular-plate 6 5) (regular-plate 6 5 :center '(0 0 10)))
                             :caps t)
                       (skin (list (regular-plate 12 4 :radius-y 7 :start-angle 15)
                                   (regular-plate 12 4 :radius-y 7 :start-angle 15
                                                  :center '(1 2 8)))
                             :caps t)))
    (let ((m (measure-mesh solid)))
      (dolist (z '(2.5 5 7.5))
        (let ((mine (section-measure m z)))
          (is-near (section-girth solid z :level 0) (first mine) 1d-9)
          (is-near (first (section-extent solid z :level 0)) (second mine) 1d-9)
          (is-near (second (section-extent solid z :level 0)) (third mine) 1d-9)))))
  ;; a hexagon of radius 5 is 30 round at any height
  (is-near 30 (section-girth (skin (list (regular-plate 6 5) (regular-plate 6 5 :center '(0 0 10)))
                                   :caps t)
                             4 :level 0)
           1d-9))
