;;; figure.lisp -- the figure as it is checked: at rest (the T-pose it is built in) from the
;;; front, side and back, in each of the ten everyday poses of *EVERYDAY-POSES*, and close
;;; views of the shoulder and armpit with the arms at the sides and of the chin; every
;;; picture 320 x 480 (the close views 320 x 320), the surface subdivided twice.  For each
;;; pose it prints the crossing pairs of the level-2 surface and its volume change.
;;; Run from the repository root:  ./dessin examples/figure.lisp [OUTPUT-FOLDER]

(require "body")

(defun out (name) (format nil "~a/~a" (or (first *args*) ".") name))

(defun file-name (name)
  "NAME with its spaces as hyphens."
  (substitute #\- #\Space name))

(defun picture (solid name &rest options)
  (let ((path (out name)))
    (apply #'render solid path options)
    (format t "wrote ~a~%" path)))

(let ((rest (subdivide (make-body) 2)))
  (dolist (view '(:front :left :back))
    (picture rest (format nil "figure-rest-~(~a~).png" view) :view view :width 320 :height 480)))

(dolist (p *everyday-poses*)
  (let* ((body (make-body))
         (v0 (solid-volume body)))
    (pose body (second p))
    (format t "~20a ~4d crossing pairs, volume change ~9,1e~%" (first p)
            (self-crossings body :level 2) (/ (- (solid-volume body) v0) v0))
    (picture (subdivide body 2) (format nil "figure-~a.png" (file-name (first p)))
             :view :three-quarter :width 320 :height 480)))

(let ((body (make-body)))
  (pose body (second (assoc "arms at the sides" *everyday-poses* :test #'string=)))
  (let ((surface (subdivide body 2)))
    (picture surface "figure-shoulder.png" :view :front :width 320 :height 320
             :frame '((2 -15 112) (32 15 158)))
    (picture surface "figure-armpit.png" :azimuth -60 :elevation -10 :width 320 :height 320
             :frame '((8 -15 112) (32 15 150)))))

(picture (subdivide (make-body) 2) "figure-chin.png" :azimuth -35 :elevation -15
         :width 320 :height 320 :frame '((-12 -10 140) (12 15 168)))
