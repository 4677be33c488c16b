;;; figures.lisp -- women and men of any size: MAKE-BODY's average man and woman, a light
;;; and a heavy man (60 and 110 kg) and a light and a heavy woman (50 and 95 kg), each alone
;;; from the front at rest and from the side with the arms lowered (320 x 480), and the six
;;; side by side, arms lowered, from the front and the side (figures-front.png,
;;; figures-side.png, 640 x 270); every surface subdivided twice.  For each it prints its
;;; measures against the reference (BODY-MEASURE-TABLE).
;;; Run from the repository root:  ./dessin examples/figures.lisp [OUTPUT-FOLDER]

(require "body-measures")

(defparameter *figures*
  '(("man" :sex :male) ("woman" :sex :female)
    ("man-60kg" :sex :male :mass 60) ("man-110kg" :sex :male :mass 110)
    ("woman-50kg" :sex :female :mass 50) ("woman-95kg" :sex :female :mass 95))
  "(file-name make-body-arguments ...) of the figures drawn.")

(defun out (name) (format nil "~a/~a" (or (first *args*) ".") name))

(defun picture (solid name &rest options)
  (let ((path (out name)))
    (apply #'render solid path options)
    (format t "wrote ~a~%" path)))

(defun side-by-side (solids path)
  "Write the SOLIDS, one after another, as one OBJ file at PATH (each its own object) and
read it back as one solid, to draw them in one picture."
  (with-open-file (s path :direction :output :if-exists :supersede)
    (let ((base 1))
      (dolist (solid solids)
        (format s "o figure~%")
        (dolist (p (solid-vertices solid))
          (format s "v ~f ~f ~f~%" (first p) (second p) (third p)))
        (dolist (f (solid-faces solid))
          (format s "f~{ ~d~}~%" (mapcar (lambda (k) (+ k base)) f)))
        (setq base (+ base (length (solid-vertices solid)))))))
  (read-obj path))

(defun lowered (args)
  "The level-2 surface of the figure of ARGS with its arms at its sides."
  (let ((b (apply #'make-body args)))
    (pose b (second (assoc "arms at the sides" *everyday-poses* :test #'string=)))
    (subdivide b 2)))

;; each alone: from the front at rest (the T-pose), from the side with the arms lowered (so
;; that the arm does not hide the face)
(dolist (f *figures*)
  (let* ((args (rest f))
         (body (apply #'make-body args)))
    (format t "~&~a~%" (first f))
    (body-measure-table :body body :sex (getf args :sex) :mass (getf args :mass))
    (picture (subdivide body 2) (format nil "figure-~a-front.png" (first f))
             :view :front :width 320 :height 480)
    (picture (lowered args) (format nil "figure-~a-side.png" (first f))
             :view :left :width 320 :height 480)))

;; side by side, 60 cm apart along x for the front view and 45 along y for the side view,
;; the arms lowered so that they fit
(let ((lowered (mapcar (lambda (f) (lowered (rest f))) *figures*))
      (tmp (out "figures.obj")))
  (let ((row (side-by-side (let ((i -1))
                             (mapcar (lambda (s) (translate s (* -60 (incf i)) 0 0)) lowered))
                           tmp)))
    (picture row "figures-front.png" :view :front :width 640 :height 270))
  (let ((row (side-by-side (let ((i -1))
                             (mapcar (lambda (s) (translate s 0 (* -45 (incf i)) 0)) lowered))
                           tmp)))
    (picture row "figures-side.png" :view :left :width 640 :height 270))
  (delete-file tmp))
