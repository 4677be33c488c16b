;;; animate.lisp -- an elbow flexing from 0 to 140 degrees as numbered frames
;;; (elbow-000.png ... elbow-140.png) and as one animated PNG of them all (elbow.png, which
;;; browsers play in a loop), every picture seen by one camera.  At each frame it prints the volume of the elbow's
;;; joint region posed by the paper's method -- the muscle function moves the connection
;;; plates, the control plates rescale to hold the rest volume -- beside the same region
;;; posed by linear blend skinning, which holds nothing; and the smooth surface's volume
;;; (two subdivisions) for both.
;;; Run from the repository root:  ./dessin examples/animate.lisp [OUTPUT-FOLDER [ANGLE...]]
;;; Angles after the folder draw only those frames (and no animation), so that frames can
;;; be shared between processes, e.g. with GNU parallel:
;;;   parallel ./dessin examples/animate.lisp out {} ::: 0 10 20 30 40 50 60 70
;;; (every process computes the same camera box, so the frames match).

(require "body")

(defun out (name) (format nil "~a/~a" (or (first *args*) ".") name))

(defparameter *all-angles* '(0 10 20 30 40 50 60 70 80 90 100 110 120 130 140))

(defparameter *angles*
  (if (rest *args*)
      (mapcar (lambda (a) (parse-integer a)) (rest *args*))
      *all-angles*))

(defun box-union (a b)
  "The bounding box of the boxes A and B, each ((xmin ymin zmin) (xmax ymax zmax))."
  (list (mapcar #'min (first a) (first b)) (mapcar #'max (second a) (second b))))

(defun sweep-box (arm)
  "The box holding ARM's control polyhedron at every angle of the flex, so that every frame
is drawn by one camera (the smooth surface lies inside its control polyhedron's box)."
  (let ((box (solid-bounds arm)))
    (dolist (angle *all-angles* box)
      (rotate-joint arm "right-elbow" :y (- angle))
      (setf box (box-union box (solid-bounds arm))))))

(let* ((arm (make-arm))
       (region0 (joint-region-volume arm "right-elbow"))
       (surface0 (solid-volume (subdivide arm 2)))
       (box (sweep-box arm))
       (frames nil))
  (skin-weights arm)
  (format t "elbow region at rest ~,2f cm^3, arm surface ~,2f cm^3~%" region0 surface0)
  (format t "angle  region: plates       lbs  |  surface: plates       lbs~%")
  (dolist (angle *angles*)
    (rotate-joint arm "right-elbow" :y (- angle))
    (let* ((region (joint-region-volume arm "right-elbow"))
           (surface (subdivide arm 2))
           (path (out (format nil "elbow-~3,'0d.png" angle))))
      (render surface path :view :front :width 400 :height 400 :frame box)
      (push surface frames)
      (let ((volume (solid-volume surface)))
        (rotate-joint arm "right-elbow" :y (- angle) :method :lbs)
        (format t "~5d  ~14,2f ~9,2f  |  ~15,2f ~9,2f   wrote ~a~%"
                angle region (joint-region-volume arm "right-elbow")
                volume (solid-volume (subdivide arm 2)) path))
      (rotate-joint arm "right-elbow" :y (- angle))))
  (unless (rest *args*)
    (let ((path (out "elbow.png")))
      (write-apng (reverse frames) path :view :front :width 400 :height 400 :frame box :delay 0.1)
      (format t "wrote ~a (~a frames, 0.1 s each)~%" path (length frames)))))
