;;; Error messages name their function once ("RENDER: unknown view", never "RENDER: RENDER:"
;;; or "WRITE-SVG: write-svg:"), an unknown joint, part or face lists the ones there are, and
;;; RENDER refuses a file name it would not write. Every geometry builtin is driven with many
;;; bad argument lists; each message is checked.

(defvar *seed* 20261221)
(defun rnd (n)
  (setq *seed* (mod (+ (* *seed* 1103515245) 12345) 2147483648))
  (mod (floor *seed* 65536) n))
(defun pick-one (list) (nth (rnd (length list)) list))

(defun hexz (z &key control) (regular-plate 6 1.0 :center (list 0 0 z) :control control))

(defun make-upper ()
  "upper -- elbow -- fore -- wrist -- hand, the solid named upper."
  (glue (skin (list (hexz 0) (hexz 1 :control t) (hexz 2)) :name "upper")
        (null-solid (hexz 3) :name "elbow")
        (skin (list (hexz 4) (hexz 5 :control t) (hexz 6)) :name "fore")
        (null-solid (hexz 7) :name "wrist")
        (skin (list (hexz 8) (hexz 9 :control t) (hexz 10)) :name "hand")))

(defvar *upper* (make-upper))
(defvar *nowhere* "/nonexistent-dessin-folder/")

(defun message-of (thunk)
  (handler-case (progn (funcall thunk) nil)
    (error (e) (format nil "~a" e))))

(defun name-variants (name)
  "How a function's name may be spelt in a message: SAVE-MODEL, save-model, save_model."
  (let ((up (string-upcase name)) (down (string-downcase name)))
    (list up down (substitute #\_ #\- down))))

(defun occurrences (part whole)
  (do ((n 0 (1+ n)) (at (search part whole) (search part whole :start2 (1+ at))))
      ((null at) n)))

(defun names-once-p (name msg)
  "True when MSG begins with NAME: and names NAME nowhere else: not as another NAME: in any
spelling, nor in capitals (the words skin, plate, glue may stand in the text)."
  (let ((head (format nil "~a: " (string-upcase name))))
    (and (eql 0 (search head msg))
         (let ((rest (subseq msg (length head))))
           (and (not (search (string-upcase name) rest))
                (notany (lambda (v) (search (format nil "~a:" v) rest)) (name-variants name)))))))

;;; ---- every builtin, many bad calls --------------------------------------------------

(defparameter *signatures*
  ;; (name kinds...) in the order of the required arguments
  '((plate :points) (regular-plate :count :real) (plate-points :plate) (plate-center :plate)
    (plate-size :plate) (plate-normal :plate) (plate-control-p :plate) (resample-plate :plate :count)
    (translate :any :real :real :real) (scale :any :real) (rotate :any :axis :real)
    (skin :plates) (null-solid :plate) (glue :solid :solid) (connection :solid :faces)
    (rename-face :solid :name :name) (subdivide :solid :count)
    (solid-parts :solid) (solid-joints :solid) (solid-face-names :solid) (solid-vertex-count :solid)
    (solid-face-count :solid) (solid-edge-count :solid) (solid-euler :solid) (solid-vertices :solid)
    (solid-faces :solid) (solid-volume :solid) (solid-area :solid) (solid-centroid :solid)
    (solid-bounds :solid) (faces-near :solid :point :real) (nearest-vertex :solid :point)
    (rotate-joint :solid :name :axis :real) (pose :solid :settings) (joint-angle :solid :name :axis)
    (reset-pose :solid) (joint-region-volume :solid :name) (move-vertex :solid :count :real :real :real)
    (skin-weights :solid) (joint-info :solid :name)
    (write-obj :solid :path) (write-off :solid :path) (write-ply :solid :path) (write-stl :solid :path)
    (read-off :path) (read-obj :path) (save-model :solid :path) (load-model :path)
    (render :solid :path) (pick :solid :real :real) (write-svg :solid :path)))

(defun odd-value ()
  (pick-one (list nil t 0 -1 7 1.5 -2/3 1d300 #\a '(1 2) '(0 0 0) '(1 . 2) #(1 2 3) :bogus
                  'elbo "" (hexz 0) *upper* (null-solid (hexz 0)) (make-hash-table))))

(defun value-of (kind)
  (if (= 0 (rnd 3))
      (odd-value)
      (ecase kind
        (:any (pick-one (list (hexz 0) *upper* 5)))
        (:points (pick-one '(((0 0 0) (1 0 0)) ((0 0 0) (0 0 0) (1 0 0)) ((0 0 0) (1 0 0) (2 0 0))
                             ((0 0 0) (1 0 0) (0 1 0)))))
        (:plate (pick-one (list (hexz 0) (regular-plate 3 1.0))))
        (:plates (pick-one (list (list (hexz 0)) (list (hexz 0) (hexz 0)) (list (hexz 0) 5))))
        (:solid (pick-one (list *upper* *upper* (null-solid (hexz 0)) (skin (list (hexz 0) (hexz 1))))))
        (:count (pick-one '(0 1 2 3 -1 100000000 2.5)))
        (:real (pick-one '(0 1 -1 90 1d300 -1d300 1/3)))
        (:axis (pick-one '(:x :y :z :w (0 0 0) (1 0 0))))
        (:point (pick-one '((0 0 0) (1 2) (0 0 1d300) (a b c))))
        (:faces (pick-one '((0) (0 1) (1000) (0 0) (-1))))
        (:name (pick-one '("elbo" "nope" "elbow" "wrist" "start" :end "")))
        (:settings (pick-one '((("elbo" :x 10)) (("elbow" :w 10)) (("elbow" :x 1d300)) (5))))
        (:path (pick-one (list (concatenate 'string *nowhere* "a.obj")
                               (concatenate 'string *nowhere* "a.png")
                               (concatenate 'string *nowhere* "a.svg")
                               (concatenate 'string *nowhere* "a.model")
                               (concatenate 'string *nowhere* "a.jpg")
                               ""))))))

(deftest no-message-names-its-function-twice ()
  (let ((calls 0) (errors 0) (bad nil))
    (dolist (sig *signatures*)
      (dotimes (i 40)
        (let* ((args (mapcar #'value-of (rest sig)))
               (msg (message-of (lambda () (apply (first sig) args)))))
          (incf calls)
          (when msg
            (incf errors)
            (unless (names-once-p (symbol-name (first sig)) msg)
              (push msg bad))))))
    (format t "messages: ~d calls, ~d errors checked~%" calls errors)
    (is (> errors 1000))
    (is-equal nil (remove-duplicates bad :test #'string=))))

(deftest the-messages-that-named-their-function-twice ()
  (let ((s (skin (list (hexz 0) (hexz 1)) :name "tube")))
    (is-equal "RENDER: unknown view BOGUS (front, back, left, right, top or three-quarter)"
              (message-of (lambda () (render s "/tmp/dessin-never.png" :view :bogus))))
    (is-equal "PLATE: point 1 repeats point 0"
              (message-of (lambda () (plate '((0 0 0) (0 0 0) (1 0 0))))))
    (dolist (call (list (lambda () (save-model s (concatenate 'string *nowhere* "a.model")))
                        (lambda () (write-svg s (concatenate 'string *nowhere* "a.svg")))
                        (lambda () (write-obj s (concatenate 'string *nowhere* "a.obj")))
                        (lambda () (render s (concatenate 'string *nowhere* "a.png")))))
      (let ((msg (message-of call)))
        (is (search "cannot create" msg))
        (is (search "No such file or directory" msg))))
    (is (names-once-p "SAVE-MODEL" (message-of (lambda () (save-model s (concatenate 'string *nowhere* "a.model"))))))
    (is (names-once-p "WRITE-SVG" (message-of (lambda () (write-svg s (concatenate 'string *nowhere* "a.svg"))))))
    (is (names-once-p "RESAMPLE-PLATE" (message-of (lambda () (resample-plate (hexz 0) 100000000)))))
    (is (names-once-p "NULL-SOLID" (message-of (lambda () (null-solid (hexz 0) :limits '((:x 10 -10)))))))
    ;; the old doubled forms are gone, in every spelling
    (is (names-once-p "RENDER" (message-of (lambda () (render s "/tmp/dessin-never.png" :view :bogus)))))
    (is (names-once-p "PLATE" (message-of (lambda () (plate '((0 0 0) (0 0 0) (1 0 0)))))))))

;;; ---- unknown names list the known ones ----------------------------------------------

(deftest unknown-joints-parts-and-faces-list-the-ones-there-are ()
  (is-equal "ROTATE-JOINT: upper has no joint named elbo (joints: elbow, wrist)"
            (message-of (lambda () (rotate-joint *upper* "elbo" :x 10))))
  (is-equal "JOINT-ANGLE: upper has no joint named KNEE (joints: elbow, wrist)"
            (message-of (lambda () (joint-angle *upper* 'knee :x))))
  (is-equal "POSE: upper has no joint named elbo (joints: elbow, wrist)"
            (message-of (lambda () (pose *upper* '(("elbo" :x 10))))))
  (is-equal "JOINT-REGION-VOLUME: tube has no joint named elbow (it has no joints)"
            (message-of (lambda () (joint-region-volume (skin (list (hexz 0) (hexz 1)) :name "tube") "elbow"))))
  (is-equal "RENAME-FACE: upper has no face named top (faces: start, end)"
            (message-of (lambda () (rename-face *upper* "top" "x"))))
  (is-equal "GLUE: upper has no face named shoulder (faces: start, end)"
            (message-of (lambda () (glue *upper* (skin (list (hexz 12) (hexz 13))) :at "shoulder"))))
  (is-equal "GLUE: solid has no face named start (faces: other, end)"
            (message-of (lambda () (glue *upper* (rename-face (skin (list (hexz 12) (hexz 13))) "start" "other")))))
  (signals geometry-error (rotate-joint *upper* "elbo" :x 10)))

;;; ---- render writes what its file name says ------------------------------------------

(defvar *stamp* (get-internal-real-time))
(defun tmp (name) (format nil "/tmp/dessin-messages-~a-~a" *stamp* name))

(deftest render-refuses-a-name-it-cannot-write ()
  (let ((s (skin (list (hexz 0) (hexz 1)))))
    (dolist (name '("arm.jpg" "arm.gif" "arm" "arm.png.bak" "arm.svg"))
      (let ((path (tmp name)))
        (signals file-error (render s path :width 8 :height 8))
        (is (search "PNG (.png) and binary PPM (.ppm)" (message-of (lambda () (render s path :width 8 :height 8)))))
        (is-equal nil (probe-file path))))
    ;; what it does write: PNG bytes for .png (any case), P6 for .ppm
    (dolist (name '("arm.png" "ARM.PNG" "arm.ppm"))
      (let ((path (tmp name)))
        (is-equal path (render s path :width 8 :height 8))
        (with-open-file (in path)
          (let ((b (progn (read-char in) (list (read-char in) (read-char in)))))
            (is-equal (if (search ".ppm" path) '(#\6 #\Newline) '(#\P #\N)) b)))
        (delete-file path)))))
