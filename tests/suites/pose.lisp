;;; Posing (README "Posing"): joint rotation, coefficient, muscle functions, volume by control
;;; plates, LBS for comparison, bad input.

(defun hexz (z &key control (r 1.0))
  (regular-plate 6 r :center (list 0 0 z) :control control))

(defvar *muscle-calls* nil)

(defun elbow-muscle (axis degrees)
  (push (list axis degrees) *muscle-calls*)
  (list :parent-shift (* -0.002 degrees) :child-shift (* 0.004 degrees)))

(defun make-arm (&key (muscle 'elbow-muscle) (level 0))
  (glue (skin (list (hexz 0) (hexz 4 :control t) (hexz 8)) :name "upper")
        (null-solid (hexz 10) :name "elbow" :muscle muscle :axes '(:y) :volume-level level)
        (skin (list (hexz 12) (hexz 16 :control t) (hexz 20)) :name "fore")))

(defun rel (a b) (abs (/ (- a b) b)))

(deftest arm-structure ()
  (let ((arm (make-arm)))
    (is-equal '("upper" "fore") (solid-parts arm))
    (is-equal '("elbow") (solid-joints arm))
    (is-equal 0 (joint-angle arm "elbow" :y))))

(deftest elbow-keeps-region-and-solid-volume ()
  (let* ((arm (make-arm))
         (v0 (solid-volume arm))
         (r0 (joint-region-volume arm "elbow")))
    (loop for deg from 0 to 150 by 30
          do (rotate-joint arm "elbow" :y deg)
             (is (< (rel (joint-region-volume arm "elbow") r0) 1d-9))
             (is (< (rel (solid-volume arm) v0) 1d-9))
             (is-equal deg (joint-angle arm 'elbow :y)))))

(deftest lbs-does-not-keep-volume ()
  (let* ((arm (make-arm :muscle nil))
         (v0 (solid-volume arm)))
    (skin-weights arm)
    (rotate-joint arm "elbow" :y 90 :method :lbs)
    (let ((v (solid-volume arm)))
      (format t "~&LBS at 90 degrees: rest volume ~,6f, posed ~,6f (~,3f %)~%" v0 v (* 100 (/ (- v v0) v0)))
      (is (> (rel v v0) 1d-4)))))

(deftest child-part-turns-about-the-pivot ()
  (let* ((arm (make-arm :muscle nil))
         (tip (nearest-vertex arm '(1 0 20))))
    (rotate-joint arm "elbow" :y 90)
    ;; (1 0 20) about the pivot (0 0 10) by +90 about y: z->x, x->-z
    (let ((p (nth tip (solid-vertices arm))))
      (is-near 10.0 (first p) 1d-9)
      (is-near 0.0 (second p) 1d-9)
      (is-near 9.0 (third p) 1d-9))))

(deftest joint-ring-turns-by-the-coefficient ()
  (let* ((arm (make-arm :muscle nil))
         (v (nearest-vertex arm '(1 0 10))))
    (rotate-joint arm "elbow" :y 90)
    ;; coefficient 0.5: the ring turns by 45 degrees about the pivot
    (let ((p (nth v (solid-vertices arm))))
      (is-near (cos (/ pi 4)) (first p) 1d-9)
      (is-near (- 10 (sin (/ pi 4))) (third p) 1d-9))))

(deftest muscle-function-is-called-with-axis-and-angle ()
  (let ((arm (make-arm)))
    (setf *muscle-calls* nil)
    (rotate-joint arm "elbow" :y 60)
    (is (member '(:y 60.0) *muscle-calls* :test #'equal))))

(deftest pose-then-pose-equals-pose-directly ()
  (let ((a (make-arm)) (b (make-arm)))
    (rotate-joint a "elbow" :y 40)
    (rotate-joint a "elbow" :y 100)
    (rotate-joint b "elbow" :y 100)
    (is-equal (solid-vertices b) (solid-vertices a))))

(deftest setf-joint-angle-rotates-the-joint ()
  (let ((a (make-arm)) (b (make-arm)))
    (is-equal 45 (setf (joint-angle a "elbow" :y) 45))
    (rotate-joint b "elbow" :y 45)
    (is-equal (solid-vertices b) (solid-vertices a))
    (is-equal 45 (joint-angle a "elbow" :y))))

(deftest reset-pose-gives-the-rest-positions ()
  (let* ((a (make-arm)) (rest (solid-vertices a)))
    (rotate-joint a "elbow" :y 70)
    (reset-pose a)
    (is-equal rest (solid-vertices a))
    (is-equal 0 (joint-angle a "elbow" :y))))

(deftest pose-sets-several-angles ()
  (let ((a (make-arm)) (b (make-arm)))
    (pose a '((elbow :y 45)))
    (rotate-joint b "elbow" :y 45)
    (is-equal (solid-vertices b) (solid-vertices a))))

(defun bad-muscle (axis degrees) (declare (ignore axis degrees)) (error "muscle trouble"))
(defun garbage-muscle (axis degrees) (declare (ignore axis degrees)) 42)

(deftest muscle-errors-leave-the-pose ()
  (let* ((a (make-arm :muscle 'bad-muscle)) (rest (solid-vertices a)))
    (signals error (rotate-joint a "elbow" :y 30))
    (is-equal 0 (joint-angle a "elbow" :y))
    (is-equal rest (solid-vertices a)))
  (let ((b (make-arm :muscle 'garbage-muscle)))
    (signals geometry-error (rotate-joint b "elbow" :y 30))
    (is-equal 0 (joint-angle b "elbow" :y))))

(deftest volume-level-3-holds-the-surface ()
  (let* ((arm (make-arm :level 3))
         (s0 (solid-volume (subdivide arm 3))))
    (dolist (deg '(45 90 135))
      (rotate-joint arm "elbow" :y deg)
      (is (< (rel (solid-volume (subdivide arm 3)) s0) 1d-6)))))

(deftest move-vertex-edits-the-rest-position ()
  (let* ((a (make-arm)) (v (nearest-vertex a '(1 0 0))))
    (move-vertex a v 0 0 -1)
    (is-equal '(1.0 0.0 -1.0) (nth v (solid-vertices a)))))

(deftest pose-errors ()
  (let ((a (make-arm)))
    (signals geometry-error (rotate-joint a "knee" :y 10))
    (signals type-error (rotate-joint a "elbow" :w 10))
    (signals geometry-error (rotate-joint a "elbow" :x 10))
    (signals type-error (rotate-joint a "elbow" :y "ten"))
    (signals type-error (rotate-joint a "elbow" :y 10 :method :magic))
    (signals type-error (rotate-joint 5 "elbow" :y 10))
    (signals program-error (rotate-joint a "elbow" :y))))

(deftest a-part-glued-directly-moves-with-its-joint ()
  ;; the hand is glued straight onto the forearm: it hangs below the elbow too
  (let ((arm (glue (skin (list (hexz 0) (hexz 8)) :name "upper")
                   (null-solid (hexz 10) :name "elbow")
                   (skin (list (hexz 12) (hexz 20)) :name "fore")
                   (skin (list (hexz 22) (hexz 26)) :name "hand"))))
    (rotate-joint arm "elbow" :y 90)
    ;; (1 0 26) about (0 0 10) by +90 about y goes to (16 0 9)
    (is-equal '(16.0 0.8660254037844387 11.0) (second (solid-bounds arm)))))

;;; A muscle's :pivot-shift moves the point the joint turns about

(defun raised-pivot-muscle (axis degrees)
  (declare (ignore axis degrees))
  (list :pivot-shift '(0 0 2)))

(defun bad-pivot-muscle (axis degrees)
  (declare (ignore axis degrees))
  (list :pivot-shift '(1 2)))

(deftest pivot-shift-moves-the-turning-point ()
  (let* ((arm (make-arm :muscle 'raised-pivot-muscle))
         (tip (nearest-vertex arm '(1 0 20))))
    (rotate-joint arm "elbow" :y 90)
    ;; (1 0 20) about (0 0 12) by +90 about y: (1 0 8) -> (8 0 -1), plus (0 0 12)
    (let ((p (nth tip (solid-vertices arm))))
      (is-near 8.0 (first p) 1d-9)
      (is-near 0.0 (second p) 1d-9)
      (is-near 11.0 (third p) 1d-9))
    (is-equal '(0.0d0 0.0d0 12.0d0) (mapcar (lambda (c) (float c 1d0)) (joint-pivot arm "elbow")))
    ;; saved and read back: the same pivot and the same positions
    (let* ((path "/tmp/dessin-pivot-shift.model")
           (b (progn (save-model arm path) (load-model path))))
      (is-equal (joint-pivot arm "elbow") (joint-pivot b "elbow"))
      (is-equal (solid-vertices arm) (solid-vertices b))
      (delete-file path))
    (reset-pose arm)
    (is-equal '(0.0d0 0.0d0 10.0d0) (mapcar (lambda (c) (float c 1d0)) (joint-pivot arm "elbow")))))

(defun whole-ring-muscle (axis degrees)
  (declare (ignore degrees))
  (if (eq axis :y) (list :coefficient 1) nil))

(deftest a-muscle-coefficient-turns-the-ring ()
  ;; the ring turns by the muscle's coefficient (1) instead of the joint's (0.5)
  (let* ((arm (make-arm :muscle 'whole-ring-muscle))
         (v (nearest-vertex arm '(1 0 10))))
    (rotate-joint arm "elbow" :y 90)
    (let ((p (nth v (solid-vertices arm))))
      (is-near 0.0 (first p) 1d-9)
      (is-near 9.0 (third p) 1d-9))))

(deftest muscle-scale-and-coefficient-errors ()
  ;; a muscle scale must be a positive real; a coefficient so large that times the angle it
  ;; overflows is refused, naming the joint, and the pose stays
  (dolist (bad '(0 -1 "big" nil))
    (is-equal "NULL-SOLID"
              (handler-case (progn (null-solid (hexz 0) :muscle-scale bad) nil)
                (type-error (e) (subseq (princ-to-string e) 0 10)))))
  (let ((a (make-arm :muscle nil)))
    (let ((b (glue (skin (list (hexz 0) (hexz 4 :control t) (hexz 8)) :name "upper")
                   (null-solid (hexz 10) :name "elbow" :coefficient 1d307 :axes '(:y))
                   (skin (list (hexz 12) (hexz 16 :control t) (hexz 20)) :name "fore"))))
      (is-equal "ROTATE-JOINT: joint elbow: its ring's coefficient times the angle is not a finite angle"
                (handler-case (rotate-joint b "elbow" :y 90) (geometry-error (e) (princ-to-string e))))
      (is-equal 0 (joint-angle b "elbow" :y)))
    (is (rotate-joint a "elbow" :y 90))))

(deftest pivot-shift-must-be-three-reals ()
  (let ((a (make-arm :muscle 'bad-pivot-muscle)))
    (is-equal "POSE: the muscle function of joint elbow returned a PIVOT-SHIFT that is not a list (dx dy dz) of finite reals"
              (handler-case (pose a '(("elbow" :y 30)))
                (geometry-error (e) (princ-to-string e))))
    (is-equal 0 (joint-angle a "elbow" :y))))
