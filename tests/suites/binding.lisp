;;; The binding between Lisp and the kernel: how arguments are read (names, paths, points,
;;; axes, keywords), what a bad one signals, and that a solid is left as it was when a call
;;; on it fails.

(defun tmp (name) (format nil "/tmp/dessin-binding-~a-~a" (get-internal-real-time) name))

(defun hexz (z &key control)
  (regular-plate 6 1.0 :center (list 0 0 z) :control control))

(defun message-of (thunk)
  (handler-case (progn (funcall thunk) nil)
    (error (e) (format nil "~a" e))))

(defun tube () (skin (list (hexz 0) (hexz 1)) :name "tube"))

(defun flexing-muscle (axis degrees)
  (declare (ignore axis))
  (list :child-shift (* 0.01 degrees)))

(defun make-arm ()
  (glue (skin (list (hexz 0) (hexz 4 :control t) (hexz 8)) :name "upper")
        (null-solid (hexz 10) :name "elbow" :muscle 'flexing-muscle :axes '(:y))
        (skin (list (hexz 12) (hexz 16 :control t) (hexz 20)) :name "fore")))

(deftest a-name-of-nil-gives-the-default ()
  (is-equal '("solid") (solid-parts (skin (list (hexz 0) (hexz 1)) :name nil)))
  (is-equal '("joint") (solid-joints (null-solid (hexz 0) :name nil)))
  (is-equal '("elbow") (solid-joints (null-solid (hexz 0) :name 'elbow))))

(deftest a-bad-name-is-a-type-error-naming-the-argument ()
  (signals type-error (skin (list (hexz 0) (hexz 1)) :name 5))
  (is (search "NAME" (message-of (lambda () (skin (list (hexz 0) (hexz 1)) :name 5)))))
  (signals type-error (skin (list (hexz 0) 7)))
  (signals type-error (glue (tube) (tube) :at 5))
  (signals type-error (connection (tube) '(0) :name 5))
  (signals type-error (rename-face (tube) 5 "top"))
  (is (search "NEW" (message-of (lambda () (rename-face (tube) "end" 5))))))

(deftest rename-face-names-what-is-missing-or-taken ()
  (is-equal "RENAME-FACE: tube has no face named side (faces: start, end)"
            (message-of (lambda () (rename-face (tube) "side" "top"))))
  (is-equal "RENAME-FACE: tube already has a face named START"
            (message-of (lambda () (rename-face (tube) :end :start))))
  (is-equal '("start" "top") (solid-face-names (rename-face (tube) :end "top"))))

(deftest an-empty-path-is-a-file-error-naming-the-function ()
  (dolist (call (list (lambda () (write-off (tube) ""))
                      (lambda () (render (tube) ""))
                      (lambda () (write-svg (tube) ""))
                      (lambda () (save-model (tube) ""))
                      (lambda () (load-model ""))))
    (signals file-error (funcall call))
    (is (search "PATH is empty" (message-of call)))))

(deftest each-picture-builtin-takes-only-its-own-keywords ()
  (let ((path (tmp "k.svg")))
    (signals program-error (render (tube) (tmp "k.png") :hidden t))
    (signals program-error (pick (tube) 10 10 :samples 2))
    (signals program-error (pick (tube) 10 10 :color '(1 0 0)))
    (signals program-error (write-svg (tube) path :shading :flat))
    (is-equal path (write-svg (tube) path :width 40 :height 40 :background '(0 0 0)))
    (is (search "#000000" (with-open-file (f path) (let ((s "")) (loop for l = (read-line f nil) while l do (setq s (concatenate 'string s l))) s))))
    (is (or (null (pick (tube) 10 10 :width 40 :height 40 :overlay (tube)))
            (integerp (pick (tube) 10 10 :width 40 :height 40 :overlay (tube)))))))

(deftest a-plate-prints-its-size-and-center ()
  (is-equal "#<plate 6 center (0.0 0.0 2.5)>" (format nil "~a" (hexz 2.5)))
  (is-equal "#<plate 6 control center (0.0 0.0 1.0e7)>" (format nil "~a" (hexz 1d7 :control t))))

(deftest points-are-read-one-way ()
  (is-equal 3 (plate-size (plate (list '(0 0 0) #(1 0 0) (list 0 1 0)))))
  (signals type-error (plate (list '(0 0 0) '(1 0 0) '(0 1))))
  (signals type-error (plate (list '(0 0 0) '(1 0 "x") '(0 1 0))))
  (is (search "POINTS" (message-of (lambda () (plate (list '(0 0 0) '(1 0 0) 5))))))
  (signals type-error (plate '((0 0 0) (1 0 0) (0 1 0)) :center '(0 0)))
  (signals geometry-error (plate '((0 0 0) (1 0 0)))))

(deftest axes-are-read-one-way ()
  (signals type-error (null-solid (hexz 0) :axes '(:w)))
  (signals type-error (null-solid (hexz 0) :axes :w))
  ;; one axis may be given alone, without a list
  (let ((arm (glue (skin (list (hexz 0) (hexz 4 :control t) (hexz 8)) :name "upper")
                   (null-solid (hexz 10) :name "elbow" :axes :y)
                   (skin (list (hexz 12) (hexz 16 :control t) (hexz 20)) :name "fore"))))
    (signals geometry-error (rotate-joint arm "elbow" :x 10))
    (rotate-joint arm "elbow" :y 10)
    (is-equal 10 (joint-angle arm "elbow" :y)))
  (signals type-error (null-solid (hexz 0) :limits '((:w 0 10))))
  (signals type-error (rotate (hexz 0) :w 10))
  (signals type-error (joint-angle (make-arm) "elbow" :w))
  (is-equal 0 (joint-angle (make-arm) "elbow" :y)))

(deftest a-bad-volume-level-leaves-the-pose ()
  (let* ((arm (make-arm)) (rest (solid-vertices arm)))
    (let ((*volume-level* :high))
      (signals type-error (rotate-joint arm "elbow" :y 30))
      (signals type-error (move-vertex arm 0 0 0 1)))
    (is-equal 0 (joint-angle arm "elbow" :y))
    (is-equal rest (solid-vertices arm))
    (rotate-joint arm "elbow" :y 30)
    (is-equal 30 (joint-angle arm "elbow" :y))))

(defun edited-model-file (edit)
  "Save an arm, apply EDIT to its form, and write the form back; returns the path."
  (let ((path (tmp "arm.lisp")) (form nil))
    (save-model (make-arm) path)
    (with-open-file (f path) (setq form (read f)))
    (funcall edit form)
    (with-open-file (f path :direction :output :if-exists :supersede)
      (prin1 form f))
    path))

(deftest load-model-checks-vertex-parts ()
  ;; the arm has 2 parts and 1 joint: part ids run from -1 (the joint's ring) to 1
  (is-equal '("upper" "fore")
            (solid-parts (load-model (edited-model-file (lambda (form) form)))))
  (signals file-error
           (load-model (edited-model-file
                        (lambda (form) (setf (first (getf (cddr form) :vertex-parts)) -2)))))
  (signals file-error
           (load-model (edited-model-file
                        (lambda (form) (setf (first (getf (cddr form) :vertex-parts)) 2))))))

(deftest load-model-of-unreadable-text-names-the-file ()
  (let ((path (tmp "cut.lisp")))
    (with-open-file (f path :direction :output :if-exists :supersede)
      (format f "(:dessin-model 1 :name \"x\" :rest ((0 0 0)"))
    (signals file-error (load-model path))
    (let ((msg (message-of (lambda () (load-model path)))))
      (is (search "LOAD-MODEL" msg))
      (is (search path msg)))))

(deftest max-faces-must-be-a-positive-integer ()
  (let ((*max-faces* -1))
    (signals type-error (subdivide (tube))))
  (let ((*max-faces* 10))
    (signals storage-condition (subdivide (tube))))
  (let ((*max-faces* nil))
    ;; a hexagonal prism: F + E + V = 8 + 18 + 12
    (is-equal 38 (solid-face-count (subdivide (tube))))))

(deftest a-joint-is-named-like-any-other-name ()
  (let ((arm (make-arm)))
    (is-equal 0 (joint-angle arm 'elbow :y))
    (is-equal 0 (joint-angle arm "ELBOW" :y))
    (is-equal 0 (joint-angle arm 0 :y))
    (signals type-error (joint-angle arm nil :y))
    (signals type-error (joint-angle arm 1.5 :y))
    (is (search "JOINT" (message-of (lambda () (joint-angle arm 1.5 :y)))))
    (signals geometry-error (joint-angle arm 1 :y))))
