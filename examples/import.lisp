;;; import.lisp -- an outside mesh read, subdivided and rendered: examples/frame.off, a
;;; square picture frame of 16 quads written by hand (a torus: Euler characteristic 0),
;;; rounded by Doo-Sabin subdivision into a smooth ring.
;;; Run it as  ./dessin examples/import.lisp [OUTPUT-FOLDER]  (from any folder: the mesh is
;;; found beside this script).

(defun out (name) (format nil "~a/~a" (or (first *args*) ".") name))

(defun beside-this-script (name)
  (let ((slash (position #\/ *load-pathname* :from-end t)))
    (concatenate 'string (if slash (subseq *load-pathname* 0 (1+ slash)) "") name)))

(let ((mesh (read-off (beside-this-script "frame.off"))))
  (format t "read frame.off: ~a vertices, ~a faces, ~a edges, Euler characteristic ~a, volume ~,3f~%"
          (solid-vertex-count mesh) (solid-face-count mesh) (solid-edge-count mesh)
          (solid-euler mesh) (solid-volume mesh))
  (dolist (level '(1 2 3))
    (let ((surface (subdivide mesh level))
          (path (out (format nil "frame-~a.png" level))))
      (format t "level ~a: ~a faces, Euler characteristic ~a, volume ~,3f~%"
              level (solid-face-count surface) (solid-euler surface) (solid-volume surface))
      (render surface path :view :three-quarter :overlay mesh)
      (format t "wrote ~a~%" path)))
  (let ((path (out "frame.obj")))
    (write-obj (subdivide mesh 3) path :normals t)
    (format t "wrote ~a~%" path)))
