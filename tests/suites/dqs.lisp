;;; Dual-quaternion skinning, (rotate-joint ... :method :dqs): the second skinning baseline
;;; beside LBS, on the body's arm (make-arm) and the whole body.  Every vertex moves rigidly,
;;; so a bend keeps each vertex's distance to the pivot and a twist its distance to the axis,
;;; where LBS pulls the band around the joint inward (the candy wrapper).

(require "body")

(defun dist (a b) (sqrt (reduce #'+ (mapcar (lambda (x y) (expt (- x y) 2)) a b))))

;; distance from p to the line through c along x
(defun axis-distance (p c) (sqrt (+ (expt (- (second p) (second c)) 2) (expt (- (third p) (third c)) 2))))

(defun worst (fn &rest lists) (reduce #'max (apply #'mapcar fn lists) :initial-value 0))

(deftest dqs-at-angle-zero-is-the-rest-pose ()
  (let* ((a (make-arm)) (rest (solid-vertices a)))
    (rotate-joint a "right-elbow" :z 0 :method :dqs)
    (is-equal rest (solid-vertices a))
    (pose a '(("right-elbow" :x 0) ("right-wrist" :y 0)) :method :dqs)
    (is-equal rest (solid-vertices a))))

(deftest dqs-bend-keeps-every-distance-to-the-pivot ()
  (let* ((a (make-arm)) (rest (solid-vertices a)) (c (joint-pivot a "right-elbow")))
    (dolist (deg '(45 90 135))
      (rotate-joint a "right-elbow" :z deg :method :dqs)
      (let ((d (worst (lambda (p q) (abs (- (dist p c) (dist q c)))) (solid-vertices a) rest)))
        (format t "~&dqs, elbow :z ~a: worst change of a distance to the pivot ~,1e~%" deg d)
        (is (< d 1d-9)))
      (rotate-joint a "right-elbow" :z deg :method :lbs)
      ;; LBS pulls the band in: some vertex comes more than 1 % nearer the pivot
      (is (> (worst (lambda (p q) (- (/ (dist q c) (dist p c)) 1)) (solid-vertices a) rest) 0.01)))))

(deftest dqs-far-vertices-move-rigidly ()
  ;; 90 about z through the pivot c: (x y z) -> (cx - (y - cy), cy + (x - cx), z); the
  ;; forearm's far half and the hand turn so, the upper arm away from the elbow stays
  (let* ((a (make-arm)) (rest (solid-vertices a)) (c (joint-pivot a "right-elbow"))
         (far 0) (near 0))
    (rotate-joint a "right-elbow" :z 90 :method :dqs)
    (loop for p in rest for q in (solid-vertices a)
          do (cond ((> (first p) (+ (first c) 8))
                    (incf far)
                    (is (< (dist q (list (- (first c) (- (second p) (second c)))
                                         (+ (second c) (- (first p) (first c)))
                                         (third p)))
                           1d-9)))
                   ((< (first p) (- (first c) 8))
                    (incf near)
                    (is (< (dist q p) 1d-12)))))
    (format t "~&~a vertices turned rigidly, ~a kept~%" far near)
    (is (> far 20))
    (is (> near 20))))

;; twisting the forearm about its own axis x (the candy wrapper): with DQS every vertex
;; keeps its distance to the axis and its place along it; with LBS a vertex of weight w for
;; the elbow goes to radius r |(1 - w) + w e^(i a)|, the elbow ring (w near 1/2) to about
;; r cos(a/2).  Vertices of the other joints' bands have two equal motions and keep r.
(deftest dqs-twist-keeps-the-radius-where-lbs-collapses ()
  (let* ((a (make-arm)) (rest (solid-vertices a)) (c (joint-pivot a "right-elbow"))
         (w (coerce (skin-weights a) 'list)) (deg 80) (th (* deg (/ pi 180)))
         (pulled 0) (least 1))
    (rotate-joint a "right-elbow" :x deg :method :dqs)
    (is (< (worst (lambda (p q) (+ (abs (- (axis-distance p c) (axis-distance q c)))
                                   (abs (- (first p) (first q)))))
                  (solid-vertices a) rest)
           1d-9))
    (rotate-joint a "right-elbow" :x deg :method :lbs)
    (loop for p in rest for q in (solid-vertices a) for wv in w
          do (let* ((r0 (axis-distance p c)) (r1 (axis-distance q c))
                    (k (sqrt (+ (expt (- 1 wv) 2) (* wv wv) (* 2 wv (- 1 wv) (cos th))))))
               (is (or (< (abs (- r1 r0)) 1d-9) (< (abs (- r1 (* k r0))) 1d-9)))
               (when (and (> r0 1) (< k 0.99) (< (abs (- r1 (* k r0))) 1d-9))
                 (incf pulled)
                 (setf least (min least (/ r1 r0))))))
    (format t "~&lbs twist ~a: ~a vertices pulled toward the axis, the most to ~,4f of their ~
radius (cos ~a = ~,4f)~%" deg pulled least (/ deg 2) (cos (/ th 2)))
    (is (>= pulled 6))
    (is (< (abs (- least (cos (/ th 2)))) 0.01))))

(deftest dqs-on-the-body ()
  (let* ((b (make-body)) (rest (solid-vertices b)) (c (joint-pivot b "right-knee")))
    (rotate-joint b "right-knee" :x -90 :method :dqs)
    (is (< (worst (lambda (p q) (abs (- (dist p c) (dist q c)))) (solid-vertices b) rest) 1d-9))
    ;; DQS holds no volume: the level-3 surface changes by more than 10 cm^3 (with the
    ;; knee's pivot behind the knee, a bent knee's surface grows)
    (let ((b0 (make-body)))
      (is (> (abs (- (solid-volume (subdivide b0 3)) (solid-volume (subdivide b 3)))) 10)))))

(deftest dqs-poses-do-not-accumulate ()
  (let ((a (make-arm)) (b (make-arm)))
    (rotate-joint a "right-elbow" :z 90 :method :dqs)
    (rotate-joint a "right-elbow" :z 45 :method :dqs)
    (pose b '(("right-elbow" :z 45)) :method :dqs)
    (is-equal (solid-vertices b) (solid-vertices a))
    (is-equal 45 (joint-angle a "right-elbow" :z))))

(deftest move-vertex-on-a-dqs-pose-reposes-by-dqs ()
  (let ((a (make-arm)) (b (make-arm)) (l (make-arm)) (i 60))
    (rotate-joint a "right-elbow" :z 90 :method :dqs)
    (move-vertex a i 0.5 0.25 0)
    (move-vertex b i 0.5 0.25 0)
    (rotate-joint b "right-elbow" :z 90 :method :dqs)
    (move-vertex l i 0.5 0.25 0)
    (rotate-joint l "right-elbow" :z 90 :method :lbs)
    (is (< (worst #'dist (solid-vertices a) (solid-vertices b)) 1d-12))
    (is (> (worst #'dist (solid-vertices a) (solid-vertices l)) 1d-3))))

(deftest dqs-bad-input ()
  (let* ((a (make-arm)) (before (progn (rotate-joint a "right-elbow" :z 30 :method :dqs)
                                       (solid-vertices a))))
    (signals type-error (rotate-joint a "right-elbow" :z 90 :method :dq))
    (signals type-error (pose a '(("right-elbow" :z 90)) :method "dqs"))
    (signals geometry-error (rotate-joint a "right-elbow" :z 170 :method :dqs))
    (signals error (rotate-joint a "no-such-joint" :z 10 :method :dqs))
    (is-equal before (solid-vertices a))
    (is-equal 30 (joint-angle a "right-elbow" :z))))
