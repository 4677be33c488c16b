;;; Every geometry builtin, called wrongly, signals a Lisp error naming the function: too few
;;; arguments, arguments of the wrong type, an unknown keyword. None may crash.

(defparameter *geometry-builtins*
  ;; (name minimum-argument-count)
  '((plate 1) (regular-plate 2) (plate-points 1) (plate-center 1) (plate-size 1)
    (plate-normal 1) (plate-control-p 1) (resample-plate 2) (translate 4) (scale 2)
    (rotate 3) (skin 1) (null-solid 1) (glue 2) (connection 2) (subdivide 1)
    (solid-parts 1) (solid-joints 1) (solid-vertex-count 1) (solid-face-count 1)
    (solid-edge-count 1) (solid-vertices 1) (solid-faces 1) (solid-face-names 1)
    (solid-volume 1) (solid-area 1) (solid-centroid 1) (solid-bounds 1) (solid-euler 1)
    (faces-near 3) (nearest-vertex 2) (faces-between-rings 4) (rotate-joint 4) (pose 2) (joint-angle 3)
    (reset-pose 1) (joint-region-volume 2) (move-vertex 5) (skin-weights 1)
    (write-obj 2) (write-off 2) (write-ply 2) (write-stl 2) (read-off 1) (read-obj 1)
    (save-model 2) (load-model 1) (render 2) (pick 3) (write-svg 2)))

(defun message-of (thunk)
  (handler-case (progn (funcall thunk) nil)
    (error (e) (format nil "~a" e))))

(deftest every-geometry-builtin-is-defined-and-documented ()
  (dolist (entry *geometry-builtins*)
    (is (fboundp (first entry)))
    (is (stringp (documentation (first entry) 'function)))))

(deftest too-few-arguments-are-program-errors ()
  (dolist (entry *geometry-builtins*)
    (let ((name (first entry)) (n (second entry)))
      (is (typep (handler-case (progn (apply name (make-list (1- n) :initial-element 0)) nil)
                   (error (e) e))
                 'program-error)))))

(deftest wrong-types-are-errors-naming-the-function ()
  (dolist (entry *geometry-builtins*)
    (let* ((name (first entry)) (n (second entry))
           (msg (message-of (lambda () (apply name (make-list n :initial-element #\x))))))
      (is (stringp msg))
      (is (and msg (search (symbol-name name) msg))))))

(deftest unknown-keywords-are-program-errors ()
  (let ((p (regular-plate 4 1.0)))
    (signals program-error (plate (plate-points p) :centre '(0 0 0)))
    (signals program-error (regular-plate 4 1.0 :radius 2))
    (signals program-error (skin (list p (translate p 0 0 1)) :capped t))
    (signals program-error (null-solid p :muscles nil))
    (signals program-error (subdivide (skin (list p (translate p 0 0 1))) 1 :schema :doo-sabin))))

(deftest non-finite-points-are-geometry-errors ()
  ;; no NaN or infinity can be made in Lisp, so a huge translation that overflows is the way in
  (signals error (translate (regular-plate 4 1.0) 1d308 1d308 1d308))
  (signals error (scale (regular-plate 4 1d300) 1d300)))
