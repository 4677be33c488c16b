;;; body.lisp -- the whole figure, posed naturally: arms lowered from the T-pose it is built
;;; in, elbows a little bent, the head turned a little, the right knee bent; front and side
;;; views, and the surface as an OBJ with normals.
;;; Run from the repository root:  ./dessin examples/body.lisp [OUTPUT-FOLDER]

(require "body")

(defun out (name) (format nil "~a/~a" (or (first *args*) ".") name))

(let* ((start (get-internal-real-time))
       (body (make-body))
       (rest-volume (solid-volume body)))
  (format t "body: ~a parts, ~a joints, ~a faces, ~a vertices, volume ~,1f L~%"
          (length (solid-parts body)) (length (solid-joints body))
          (solid-face-count body) (solid-vertex-count body) (/ rest-volume 1000))
  (pose body '(("right-shoulder" :y 82) ("left-shoulder" :y -82)
               ("right-shoulder" :z 6) ("left-shoulder" :z -6)
               ("right-elbow" :z 20) ("left-elbow" :z -12)
               ("neck" :z 10)
               ("right-hip" :x 22) ("right-knee" :x -40) ("right-ankle" :x -10)
               ("left-hip" :y 3) ("right-hip" :y -3)))
  (format t "posed: volume ~,1f L (relative change ~,2e)~%"
          (/ (solid-volume body) 1000) (/ (- (solid-volume body) rest-volume) rest-volume))
  (let ((surface (subdivide body 2)))
    (format t "surface after 2 subdivisions: ~a faces, volume ~,1f L~%"
            (solid-face-count surface) (/ (solid-volume surface) 1000))
    (dolist (view '(:front :right :three-quarter))
      (let ((path (out (format nil "body-~(~a~).png" view))))
        (render surface path :view view)
        (format t "wrote ~a~%" path)))
    (write-obj surface (out "body.obj") :normals t)
    (format t "wrote ~a~%" (out "body.obj")))
  (format t "took ~,2f s~%" (/ (- (get-internal-real-time) start) 1000000.0)))
