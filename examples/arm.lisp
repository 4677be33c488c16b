;;; arm.lisp -- the paper's arm: hexagonal plates, the shoulder lowered 30 degrees about y,
;;; then the elbow raised 65 degrees about y.  Flexed, the upper arm's plate by the elbow
;;; moves away and the forearm's slides onto the elbow ring: the crease on the inside of
;;; the elbow.  Run from the repository root:  ./dessin examples/arm.lisp [OUTPUT-FOLDER]

(require "body")

(defun out (name) (format nil "~a/~a" (or (first *args*) ".") name))

(let* ((arm (make-arm))
       (rest-region (joint-region-volume arm "right-elbow")))
  (format t "arm: parts ~a, joints ~a, ~a faces~%"
          (solid-parts arm) (solid-joints arm) (solid-face-count arm))
  (render (subdivide arm 2) (out "arm-rest.png") :view :front :overlay arm)
  (format t "wrote ~a~%" (out "arm-rest.png"))
  ;; a positive angle turns counter-clockwise seen from +y: it lowers an arm along +x
  (rotate-joint arm "right-shoulder" :y 30)
  ;; the elbow frame turned with the upper arm; -65 about its y raises the forearm
  (rotate-joint arm "right-elbow" :y -65)
  (format t "shoulder ~a, elbow ~a degrees about y~%"
          (joint-angle arm "right-shoulder" :y) (joint-angle arm "right-elbow" :y))
  (format t "elbow region volume: rest ~,3f, posed ~,3f cm^3~%"
          rest-region (joint-region-volume arm "right-elbow"))
  (let ((surface (subdivide arm 2)))
    (render surface (out "arm.png") :view :front :overlay arm)
    (format t "wrote ~a~%" (out "arm.png"))
    (render surface (out "arm-elbow.png") :view :front :azimuth 0 :elevation 0
            :distance 60 :fov 30)
    (format t "wrote ~a~%" (out "arm-elbow.png"))
    (write-svg arm (out "arm.svg") :view :front :hidden t)
    (format t "wrote ~a~%" (out "arm.svg"))))
