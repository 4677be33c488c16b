;;; trunk.lisp -- the trunk's control polyhedron (chest of seven sagittal sections and two
;;; control sections under the arms, abdomen with its control plate Q6, waist joint, pelvis)
;;; and its surface after one subdivision, drawn with the control polyhedron over it.
;;; Run from the repository root:  ./dessin examples/trunk.lisp [OUTPUT-FOLDER]

(require "body")

(defun out (name) (format nil "~a/~a" (or (first *args*) ".") name))

(let* ((trunk (make-trunk))
       (surface (subdivide trunk 1)))
  (format t "trunk control polyhedron: ~a faces, ~a vertices, Euler characteristic ~a~%"
          (solid-face-count trunk) (solid-vertex-count trunk) (solid-euler trunk))
  (format t "after one subdivision:    ~a faces, ~a vertices~%"
          (solid-face-count surface) (solid-vertex-count surface))
  (format t "volume: control ~,1f L, surface ~,1f L~%"
          (/ (solid-volume trunk) 1000) (/ (solid-volume surface) 1000))
  (dolist (view '(:three-quarter :front :right))
    (let ((path (out (format nil "trunk-~(~a~).png" view))))
      (render surface path :view view :overlay trunk)
      (format t "wrote ~a~%" path))))
