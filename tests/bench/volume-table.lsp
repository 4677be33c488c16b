;;; The volume table: the relative change of the level-3 Doo-Sabin surface's volume when
;;; one joint bends, for the four ways of posing -- control plates by the paper's rule
;;; (volume level 0), control plates holding the level-3 volume, linear blend skinning and
;;; dual-quaternion skinning -- on make-arm's elbow and on the body's right elbow and knee
;;; at 45, 90 and 135 degrees.  Run by tests/bench/run.sh (make bench); prints, checks nothing.

(require "body")

(defun level3-volume (s) (solid-volume (subdivide s 3)))

(defparameter *methods*
  '(("plates, paper's rule (volume level 0)" :plates 0)
    ("plates, volume level 3" :plates 3)
    ("LBS" :lbs 0)
    ("DQS" :dqs 0)))

(defun change-string (c d)
  (if (< (abs c) 5d-7)
      (format nil "~,1e" c)
      (format nil "~a~,3f % (~a~,1f)" (if (< c 0) "-" "+") (* 100 (abs c)) (if (< d 0) "-" "+") (abs d))))

(defun volume-row (make joint axis sign name method level)
  (let* ((s (funcall make))
         (v0 (level3-volume s)))
    (format t "  ~38a" name)
    (dolist (deg '(45 90 135))
      (let ((*volume-level* level))
        (rotate-joint s joint axis (* sign deg) :method method))
      (let ((v (level3-volume s)))
        (format t " ~20@a" (change-string (/ (- v v0) v0) (- v v0)))))
    (terpri)))

(defun volume-table (title make joint axis sign)
  (format t "~a: ~a about ~(~s~)~a~%" title joint axis (if (< sign 0) " (negative)" ""))
  (format t "  ~38a ~20@a ~20@a ~20@a~%" "method" "45 deg" "90 deg" "135 deg")
  (dolist (m *methods*)
    (volume-row make joint axis sign (first m) (second m) (third m))))

(format t "volume table: relative change of the whole level-3 surface's volume, one joint~%~
bent (the change in cubic centimetres in brackets)~%")
(volume-table "make-arm" #'make-arm "right-elbow" :z 1)
(volume-table "make-body" #'make-body "right-elbow" :z 1)
(volume-table "make-body" #'make-body "right-knee" :x -1)
