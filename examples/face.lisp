;;; face.lisp -- the figure's head close up: the face from the front, the side and at three
;;; quarters, on the level-2 surface (face-front.png, face-side.png, face-three-quarter.png)
;;; and the level-3 surface (the same names ending -3), 320 x 320; then the head with its
;;; control polyhedron over it (face-control.png), and the head nodding, looking up and
;;; turning (face-nod.png, face-look-up.png, face-look-right.png).  It prints the head's
;;; parts and counts and the crossing pairs of each picture's level-2 surface.
;;; Run from the repository root:  ./dessin examples/face.lisp [OUTPUT-FOLDER]

(require "body")

(defun out (name) (format nil "~a/~a" (or (first *args*) ".") name))

(defparameter *frame* '((-10 -11 149) (10 15 177))
  "The box the close views frame: the head and its ears, chin to crown.")

(defun picture (solid name &rest options)
  (let ((path (out name)))
    (apply #'render solid path :width 320 :height 320 :frame *frame* options)
    (format t "wrote ~a~%" path)))

(let ((head (make-head)))
  (format t "head: parts ~{~a~^ ~}, ~d faces, ~d vertices, ~d crossing pairs at level 2~%"
          (solid-parts head) (solid-face-count head) (solid-vertex-count head)
          (self-crossings head :level 2)))

(let ((body (make-body)))
  (dolist (level '(2 3))
    (let ((surface (subdivide body level))
          (suffix (if (= level 2) "" "-3")))
      (picture surface (format nil "face-front~a.png" suffix) :view :front)
      (picture surface (format nil "face-side~a.png" suffix) :view :right)
      (picture surface (format nil "face-three-quarter~a.png" suffix) :azimuth 35 :elevation 5)))
  (picture (subdivide body 2) "face-control.png" :azimuth 35 :elevation 5 :overlay body))

(dolist (p '(("nod" (("neck" :x -40))) ("look up" (("neck" :x 40)))
             ("look right" (("neck" :z 60)))))
  (let ((body (make-body)))
    (pose body (second p))
    (format t "~10a ~d crossing pairs~%" (first p) (self-crossings body :level 2))
    (picture (subdivide body 2) (format nil "face-~a.png" (substitute #\- #\Space (first p)))
             :azimuth 35 :elevation 5)))
