;;; The feet of foot.lisp on the figure of MAKE-BODY: heel, arch, ball and a block of toes,
;;; the ANSUR II man's foot length and breadth on the level-2 surface, a sole on the floor
;;; with its arch lifted on the inner side, and the ankle's range (plantarflexion 50,
;;; dorsiflexion 20, inversion 35, eversion 25) without a crossing of the level-2 surface.

(require "body")

(defvar *body* (make-body))
(defvar *surface* (subdivide *body* 2))

(defun surface-points (surface keep)
  "The vertices (x y z) of SURFACE for which KEEP holds."
  (remove-if-not (lambda (p) (funcall keep (first p) (second p) (third p)))
                 (solid-vertices surface)))

(defun lowest (points)
  (reduce #'min (mapcar #'third points)))

(deftest foot-length-and-breadth-within-3-percent ()
  (let* ((length (first (section-extent *surface* 5.6 :level 0 :axis :x :part "right-foot")))
         (breadth (loop for z from 0.25 to 5 by 0.25
                        maximize (first (section-extent *surface* z :level 0 :part "right-foot"))))
         (left (first (section-extent *surface* -5.6 :level 0 :axis :x :part "left-foot"))))
    (format t "~&foot length ~,2f (27.1), breadth ~,2f (10.2)~%" length breadth)
    (is (< (abs (- length 27.1)) (* 0.03 27.1)))
    (is (< (abs (- breadth 10.2)) (* 0.03 10.2)))
    (is-near length left 1d-9)))

(deftest foot-heel-ball-and-toes ()
  (let* ((ankle (joint-pivot *body* "right-ankle"))
         (foot (surface-points *surface* (lambda (x y z) (and (< 0 x 13) (< -20 y 20) (< z 4)))))
         (heel (reduce #'min (mapcar #'second foot)))
         (toe (reduce #'max (mapcar #'second foot))))
    ;; the heel reaches about a third of the foot behind the ankle (de Leva's markers)
    (is-near (* 0.33 (- toe heel)) (- (second ankle) heel) 1.5)
    ;; the sole stands on the floor, at the heel and at the ball
    (is (< 0 (lowest foot) 0.3))
    (is (< (lowest (remove-if-not (lambda (p) (< (second p) -9)) foot)) 0.6))
    (is (< (lowest (remove-if-not (lambda (p) (< 4 (second p) 8)) foot)) 0.6))
    ;; the arch: under the midfoot the inner side of the sole is off the floor, the outer not
    (let ((inner (lowest (remove-if-not (lambda (p) (and (< -1 (second p) 2) (< (first p) 4))) foot)))
          (outer (lowest (remove-if-not (lambda (p) (and (< -1 (second p) 2) (> (first p) 7))) foot))))
      (format t "~&sole under the arch: inner ~,2f outer ~,2f~%" inner outer)
      (is (> (- inner outer) 0.5)))
    ;; the toes' front slants back from the big toe (inside) to the little toe (outside)
    (let ((big (reduce #'max (mapcar #'second (remove-if-not (lambda (p) (< 3 (first p) 5)) foot))))
          (little (reduce #'max (mapcar #'second (remove-if-not (lambda (p) (< 8 (first p) 9.5)) foot)))))
      (is (> (- big little) 1.0)))))

(deftest ankle-range-does-not-cross ()
  (dolist (a '((:x -50) (:x 20) (:y 35) (:y -25)))
    (dolist (side '(:right :left))
      (let ((b (translate *body* 0 0 0))
            (deg (if (and (eq side :left) (eq (first a) :y)) (- (second a)) (second a))))
        (pose b (list (list (format nil "~(~a~)-ankle" side) (first a) deg)))
        (let ((n (self-crossings b :level 2)))
          (format t "~&~(~a~) ankle ~a ~4d: ~d crossing pairs~%" side (first a) deg n)
          (is-equal (list side a 0) (list side a n))))))
  ;; and the limits stop it there
  (let ((b (make-body)))
    (signals error (rotate-joint b "right-ankle" :x -55))
    (signals error (rotate-joint b "right-ankle" :y 40))))

(deftest ankle-bends-the-foot ()
  ;; pointing the foot (plantarflexion, -x) brings the toes down and back under the ankle
  (let* ((tip (nearest-vertex *body* '(5.7 16 1.2)))
         (rest (nth tip (solid-vertices *body*)))
         (b (make-body)))
    (pose b '(("right-ankle" :x -50)))
    (let ((p (nth tip (solid-vertices b))))
      (is (< (third p) (- (third rest) 5)))
      (is (< (second p) (- (second rest) 3))))))

(deftest feet-scale-with-the-figure ()
  ;; a figure scaled by height has feet scaled alike; a girth scale widens and thickens the
  ;; foot, not lengthens it, and keeps the sole on the floor
  (let* ((k (/ 162.8 175.6))
         (short (subdivide (make-body :height 162.8) 2))
         (wide (let ((*body-girth-scale* 1.2)) (subdivide (make-foot :right) 2)))
         (plain (subdivide (make-foot :right) 2)))
    (is-near (* k (first (section-extent *surface* 5.6 :level 0 :axis :x :part "right-foot")))
             (first (section-extent short (* k 5.6) :level 0 :axis :x :part "right-foot")) 1d-6)
    (let ((b0 (solid-bounds plain)) (b1 (solid-bounds wide)))
      ;; each plate widens about its own centre, the plates' centres stay: about 1.2 wider
      (let ((ratio (/ (- (first (second b1)) (first (first b1)))
                      (- (first (second b0)) (first (first b0))))))
        (is (< 1.17 ratio 1.21)))
      (is-near (- (second (second b0)) (second (first b0)))
               (- (second (second b1)) (second (first b1))) 1d-6)
      (is-near (* 1.2 (third (first b0))) (third (first b1)) 1d-6))))
