;;; The figure's proportions: MAKE-BODY at rest, subdivided twice, measured as an
;;; anthropometrist measures (girths round the convex hull of a horizontal section, heights,
;;; breadths, depths, joint-centre distances) against the ANSUR II male means; every measure
;;; within 3 %.  The table is printed.

(require "body-measures")

(defvar *measures* (body-measure-table (make-body)))

(deftest body-measures-cover-the-reference ()
  (is-equal (mapcar #'first *body-reference*) (mapcar #'first *measures*))
  (is-equal 20 (length *measures*)))

(deftest body-measures-within-3-percent ()
  (let ((off nil))
    (dolist (row *measures*)
      (unless (< (abs (/ (- (second row) (third row)) (third row))) 0.03)
        (push row off)))
    (is-equal nil (nreverse off))))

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
  (let* ((k (/ 162.8 175.6))
         (small (measure-mesh (subdivide (make-body :height 162.8) 2)))
         (large (measure-mesh (subdivide (make-body) 2))))
    (is-near (* k (first (section-measure large 105.7)))
             (first (section-measure small (* k 105.7))) 1d-6)))

(deftest body-measures-agree-with-the-kernel ()
  ;; the Lisp sections here and the kernel's SECTION-GIRTH / SECTION-EXTENT are two
  ;; implementations of one tape measure (the kernel fans each face about its centroid
  ;; before cutting, so the two differ by hundredths of a millimetre)
  (let* ((b (make-body))
         (m (measure-mesh (subdivide b 2))))
    (dolist (z '(129.1 105.7 88.8))
      (let ((mine (section-measure m z)))
        (is-near (section-girth b z) (first mine) 1d-2)
        (is-near (first (section-extent b z)) (second mine) 1d-2)
        (is-near (second (section-extent b z)) (third mine) 1d-2)))
    (is-near (section-girth b 36.5 :part "right-shank")
             (first (section-measure m 36.5 (lambda (x y) (declare (ignore y)) (> x 0))))
             1d-2)))
