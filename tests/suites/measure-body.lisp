;;; measure-body.lisp -- the body's proportions measured on its subdivided surface, as a
;;; tape measures them, against the reference measures of an average man (US Army survey
;;; means, and joint-centre lengths scaled to his stature), and the ten everyday poses with
;;; their self-crossings and volume changes. A function file: load it and call
;;; (body-measure-table) (the body-measures library's one proportion table) or
;;; (print-pose-table); `dessin --test` runs the checks at the end.

(require "body-measures")

;; the ten everyday poses: *EVERYDAY-POSES* of the body library

(defun pose-table (&key (body (make-body)) (poses *everyday-poses*) (crossing-level 2) (volume-level 3))
  "For each pose of POSES, (name crossings parts volume-change): the self-crossings of BODY's
level-CROSSING-LEVEL surface posed so with *VOLUME-LEVEL* VOLUME-LEVEL, the three part pairs
crossing most (CROSSING-PARTS), and the relative change of the level-VOLUME-LEVEL surface's
volume from rest. A pose POSE refuses gives its error message in place of the numbers."
  (let* ((*volume-level* volume-level)
         (v0 (progn (reset-pose body) (solid-volume (subdivide body volume-level)))))
    (mapcar (lambda (p)
              (reset-pose body)
              (handler-case
                  (progn
                    (pose body (second p))
                    (let ((parts (crossing-parts body :level crossing-level)))
                      (list (first p)
                            (reduce #'+ (mapcar #'third parts))
                            (subseq parts 0 (min 3 (length parts)))
                            (/ (- (solid-volume (subdivide body volume-level)) v0) v0))))
                (error (e) (list (first p) (format nil "~a" e)))))
            poses)))

(defun print-pose-table (&key (body (make-body)) (poses *everyday-poses*) (stream t) rows)
  "Print POSE-TABLE's rows (or ROWS): the pose, its crossing pairs at level 2, the level-3
volume change at *volume-level* 3, and where it crosses most. Returns the rows."
  (let ((rows (or rows (pose-table :body body :poses poses))))
    (format stream "~&~18a ~9@a ~12@a  ~a~%" "pose" "crossings" "volume" "crossing most")
    (dolist (r rows)
      (if (stringp (second r))
          (format stream "~18a ~a~%" (first r) (second r))
          (format stream "~18a ~9d ~12,2e  ~{~{~a/~a ~d~}~^, ~}~%"
                  (first r) (second r) (fourth r) (third r))))
    rows))

(deftest the-pose-table-poses-the-body ()
  (let ((rows (print-pose-table)))
    (is-equal 10 (length rows))
    ;; every pose succeeds and keeps the whole level-3 volume (the volume rule at level 3)
    (is (every (lambda (r) (integerp (second r))) rows))
    (is (every (lambda (r) (and (realp (fourth r)) (< (abs (fourth r)) 1d-9))) rows))
    ;; the rest pose's crossings are those SELF-CROSSINGS counts
    (is-equal (self-crossings (make-body) :level 2) (second (first rows)))))

(deftest the-proportion-table-measures-the-body ()
  ;; the library's table measures the body: its rows agree with the body's own figures
  ;; where those are plain
  (let* ((b (make-body))
         (rows (body-measure-table :body b :stream nil))
         (row (lambda (name) (second (assoc name rows :test #'string=)))))
    (is-equal (length *body-reference*) (length rows))
    (is (every (lambda (r) (and (realp (second r)) (> (second r) 0))) rows))
    (let ((bounds (solid-bounds (subdivide b 2))))
      (is-near (- (third (second bounds)) (third (first bounds))) (funcall row "stature") 1d-9))
    (is-near (/ (solid-volume (subdivide b 2)) 1000) (funcall row "volume L") 1d-9)
    (is-near (pivot-distance (joint-pivot b "right-hip") (joint-pivot b "right-knee"))
             (funcall row "thigh HJC-KJC") 1d-12)
    (let ((table (with-output-to-string (out) (body-measure-table :body b :stream out))))
      (format t "~a" table)
      (is (search "waist girth" table)))))
