;;; The ten everyday poses of the figure: each succeeds, keeps the volume, and leaves the
;;; level-2 surface free of crossing triangles (SELF-CROSSINGS counts the pairs of triangles
;;; sharing no vertex that pass through each other), except the one noted below.

(require "body")

(defparameter *not-yet-clear*
  ;; reaching up: with one pivot per shoulder the raised arm turns into the trapezius (the
  ;; pivot that lets a lowered arm hang clear of the chest moves a raised one inward); it
  ;; needs a shoulder girdle that rises with the arm.  The count is a bound, so that it can
  ;; only get better.
  '(("reaching up" 700))
  "Poses whose level-2 surface still crosses itself, with the most crossing pairs allowed.")

(defun posed-body (name &optional (level 0))
  (let ((*volume-level* level)
        (b (make-body)))
    (pose b (second (assoc name *everyday-poses* :test #'string=)))
    b))

(deftest everyday-poses-do-not-cross ()
  (dolist (p *everyday-poses*)
    (let* ((name (first p))
           (n (self-crossings (posed-body name) :level 2))
           (bound (second (assoc name *not-yet-clear* :test #'string=))))
      (format t "~&~20a ~5d crossing pairs~%" name n)
      (if bound
          (is-equal (list name t) (list name (<= n bound)))
          (is-equal (list name 0) (list name n))))))

(deftest everyday-poses-keep-the-volume ()
  ;; the paper's rule holds the control polyhedron's volume; with *volume-level* 3 the
  ;; level-3 surface's, wherever the joint regions do not overlap
  (dolist (p *everyday-poses*)
    (let* ((name (first p))
           (rest (make-body))
           (v0 (solid-volume rest))
           (v3 (solid-volume (subdivide rest 3)))
           (b0 (posed-body name 0))
           (b3 (posed-body name 3))
           (d0 (/ (- (solid-volume b0) v0) v0))
           (d3 (/ (- (solid-volume (subdivide b3 3)) v3) v3)))
      (format t "~&~20a control ~10,2e  level 3 at volume level 3 ~10,2e~%" name d0 d3)
      (is-equal (list name t) (list name (< (abs d0) 1d-9)))
      (is-equal (list name t) (list name (< (abs d3) 1d-9))))))

(deftest everyday-poses-are-mirrored ()
  ;; every everyday pose is given alike on both sides, so the posed figure is its own
  ;; mirror image: the right and left fingertips and heels mirror each other
  (dolist (p *everyday-poses*)
    (let* ((b (posed-body (first p)))
           (pts (solid-vertices b))
           (right (nth (nearest-vertex (make-body) '(95 0 140)) pts))
           (left (nth (nearest-vertex (make-body) '(-95 0 140)) pts)))
      (is-near (- (first right)) (first left) 1d-9)
      (is-near (second right) (second left) 1d-9)
      (is-near (third right) (third left) 1d-9))))

(deftest crossings-are-found ()
  ;; the count can fail: an arm pushed into the chest crosses it
  (let ((b (make-body)))
    (pose b '(("right-shoulder" :z 90) ("right-elbow" :z 150)))
    (is (< 0 (self-crossings b :level 2)))))
