;;; The ten everyday poses of the figure: each succeeds, keeps the volume, and leaves the
;;; level-2 surface free of crossing triangles (SELF-CROSSINGS counts the pairs of triangles
;;; sharing no vertex that pass through each other).

(require "body")

(defvar *rest* (make-body) "The figure at rest, built once.")
(defvar *rest-volume* (solid-volume *rest*))
(defvar *rest-volume-3* (solid-volume (subdivide *rest* 3)))

(defun posed-body (name &optional (level 0))
  "A copy of the figure at rest (TRANSLATE by nothing copies it), posed as NAME."
  (let ((*volume-level* level)
        (b (translate *rest* 0 0 0)))
    (pose b (second (assoc name *everyday-poses* :test #'string=)))
    b))

(defvar *pose-results*
  (mapcar (lambda (p)
            (let* ((name (first p))
                   (b0 (posed-body name 0))
                   (b3 (posed-body name 3)))
              (list name
                    (self-crossings b0 :level 2)
                    (/ (- (solid-volume b0) *rest-volume*) *rest-volume*)
                    (/ (- (solid-volume (subdivide b3 3)) *rest-volume-3*) *rest-volume-3*)
                    b0)))
          *everyday-poses*)
  "(name crossing-pairs control-volume-change level-3-volume-change) of every everyday
pose: the crossings of the level-2 surface, the control polyhedron's relative volume change
at volume level 0, the level-3 surface's at volume level 3; and the posed figure.")

(deftest everyday-poses-do-not-cross ()
  (dolist (r *pose-results*)
    (let ((name (first r))
          (n (second r)))
      (format t "~&~20a ~5d crossing pairs~%" name n)
      (is-equal (list name 0) (list name n)))))

(deftest everyday-poses-keep-the-volume ()
  ;; the paper's rule holds the control polyhedron's volume; with *volume-level* 3 the
  ;; level-3 surface's, wherever the joint regions do not overlap
  (dolist (r *pose-results*)
    (let ((name (first r)) (d0 (third r)) (d3 (fourth r)))
      (format t "~&~20a control ~10,2e  level 3 at volume level 3 ~10,2e~%" name d0 d3)
      (is-equal (list name t) (list name (< (abs d0) 1d-9)))
      (is-equal (list name t) (list name (< (abs d3) 1d-9))))))

(deftest everyday-poses-are-mirrored ()
  ;; every everyday pose is given alike on both sides, so the posed figure is its own
  ;; mirror image: the right and left fingertips and heels mirror each other
  (let ((right-tip (nearest-vertex *rest* '(95 0 140)))
        (left-tip (nearest-vertex *rest* '(-95 0 140))))
   (dolist (r *pose-results*)
    (let* ((b (fifth r))
           (pts (solid-vertices b))
           (right (nth right-tip pts))
           (left (nth left-tip pts)))
      (is-near (- (first right)) (first left) 1d-9)
      (is-near (second right) (second left) 1d-9)
      (is-near (third right) (third left) 1d-9)))))

(deftest crossings-are-found ()
  ;; the count can fail: an arm pushed into the chest crosses it
  (let ((b (make-body)))
    (pose b '(("right-shoulder" :z 90) ("right-elbow" :z 150)))
    (is (< 0 (self-crossings b :level 2)))))

(deftest the-girdle-is-two-turns-in-one ()
  ;; GIRDLE-PIVOT-SHIFT's centre C turns any point as the humerus's turn about the glenoid
  ;; followed by the girdle's about the clavicle's centre
  (let ((g (getf *shoulder-girdle* :glenoid))
        (k (getf *shoulder-girdle* :clavicle))
        (share (getf *shoulder-girdle* :share)))
    (dolist (deg '(-5 -30 -80 -90))
      (let ((c (girdle-pivot-shift deg)))
        (dolist (v '((3 1 -2) (30 0 5) (-7 4 12)))
          (let ((one (mapcar #'+ c (turn-about-y deg (mapcar #'- v c))))
                (two (let ((q (mapcar #'+ g (turn-about-y (* (- 1 share) deg) (mapcar #'- v g)))))
                       (mapcar #'+ k (turn-about-y (* share deg) (mapcar #'- q k))))))
            (is-near (first two) (first one) 1d-9)
            (is-near (second two) (second one) 1d-9)
            (is-near (third two) (third one) 1d-9)))))))

(deftest a-raised-arm-turns-about-the-girdle ()
  ;; reaching up: the shoulder's pivot moves up to the top of the arm and the girdle lifts it;
  ;; the left's is the right's mirror image; lowering the arm keeps the pivot below the arm
  (let ((b (fifth (assoc "reaching up" *pose-results* :test #'string=)))
        (down (fifth (assoc "arms at the sides" *pose-results* :test #'string=))))
    (let ((r (joint-pivot b "right-shoulder"))
          (l (joint-pivot b "left-shoulder"))
          (rest (joint-pivot *rest* "right-shoulder")))
      (is-near (- (first r)) (first l) 1d-9)
      (is-near (second r) (second l) 1d-9)
      (is-near (third r) (third l) 1d-9)
      (is (> (third r) (+ (third rest) 10)))
      (is-equal rest (joint-pivot down "right-shoulder")))))

(deftest a-figure-of-another-height-poses-as-the-man-does ()
  ;; the muscles' lengths scale with the figure (each joint's muscle scale is the figure's
  ;; height over the man's), so a shorter man posed is the man posed, scaled: every vertex
  ;; of the posed control polyhedron, and no crossing in any everyday pose
  (let* ((h 155)
         (k (/ h 175.6))
         (short (make-body :height h)))
    (dolist (r *pose-results*)
      (let ((name (first r)))
        (reset-pose short)
        (pose short (second (assoc name *everyday-poses* :test #'string=)))
        (let ((worst 0))
          (mapc (lambda (p q)
                  (setq worst (max worst (reduce #'max (mapcar (lambda (a b) (abs (- (* k a) b))) p q)))))
                (solid-vertices (fifth r)) (solid-vertices short))
          (is-equal (list name t) (list name (< worst 1d-9))))
        (is-equal (list name 0) (list name (self-crossings short :level 2)))))))
