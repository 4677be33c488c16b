;;; hands.lisp -- the hands and feet as they are checked: the right hand (on a stub of
;;; forearm, MAKE-HAND-ALONE) in each pose of *HAND-POSES* -- open, fist, pointing -- from
;;; the palm side, the back and the side, and the three poses as one animated picture,
;;; hand-poses.png; the fist close up from the front (its knuckles and fingers, fist-front.png)
;;; and from the thumb's side (fist-side.png); the right foot of MAKE-BODY from the outside (foot.png), from the
;;; inside (the left leg swung out of the way) and from below.  Every surface is subdivided
;;; twice; the script prints each pose's crossing pairs of the level-2 surface.
;;; Run from the repository root:  ./dessin examples/hands.lisp [OUTPUT-FOLDER]

(require "body")

(defun out (name) (format nil "~a/~a" (or (first *args*) ".") name))

(defun picture (solid name &rest options)
  (let ((path (out name)))
    (apply #'render solid path options)
    (format t "wrote ~a~%" path)))

(defparameter *hand-box* '((68 -6 132) (94 12 146))
  "The box every hand picture frames, so that the poses share one camera.")

(defparameter *posed-hands*
  (mapcar (lambda (p)
            (let ((hand (make-hand-alone :right)))
              (pose hand (hand-pose (first p) '(:right)))
              (format t "~10a ~d crossing pairs~%" (first p) (self-crossings hand :level 2))
              (list (first p) (subdivide hand 2))))
          *hand-poses*))

(dolist (h *posed-hands*)
  (let ((name (first h)) (surface (second h)))
    (picture surface (format nil "hand-~a-palm.png" name) :elevation -90 :width 320 :height 320
             :frame *hand-box*)
    (picture surface (format nil "hand-~a-back.png" name) :view :top :width 320 :height 320
             :frame *hand-box*)
    (picture surface (format nil "hand-~a-side.png" name) :view :front :width 320 :height 320
             :frame *hand-box*)))

(let ((path (out "hand-poses.png")))
  (write-apng (mapcar #'second *posed-hands*) path :delay 1.0 :azimuth 25 :elevation 30
              :width 320 :height 320 :frame *hand-box*)
  (format t "wrote ~a~%" path))

(defparameter *fist-box* '((80 -5 133.5) (89 7 142))
  "The box the fist's close-ups frame: the knuckles, the curled fingers and the thumb.")

(let ((fist (second (assoc "fist" *posed-hands* :test #'string=))))
  (picture fist "fist-front.png" :azimuth 270 :elevation 15 :width 240 :height 240
           :frame *fist-box*)
  (picture fist "fist-side.png" :view :front :width 240 :height 240 :frame *fist-box*))

(let ((surface (subdivide (make-body) 2))
      (box '((-1 -16 -1) (12 16 12))))
  (picture surface "foot.png" :view :right :width 320 :height 240 :frame box)
  (picture surface "foot-below.png" :elevation -90 :width 240 :height 320 :frame box))

;; the right foot's inner side, with the left leg swung out of the way
(let ((body (make-body)))
  (pose body '(("left-hip" :y 30)))
  (picture (subdivide body 2) "foot-inside.png" :view :left :width 320 :height 240
           :frame '((-1 -16 -1) (12 16 12))))
