;;; measure-body.lisp -- the body's proportions measured on its subdivided surface, as a
;;; tape measures them, against the reference measures of an average man (US Army survey
;;; means, and joint-centre lengths scaled to his stature), and the ten everyday poses with
;;; their self-crossings and volume changes. A function file: load it and call
;;; (print-proportion-table (make-body)) or (print-pose-table); `dessin --test` runs the
;;; checks at the end.
;;;
;;; Every measure is taken at rest (the T-pose MAKE-BODY builds) on the level-2 surface:
;;; girths are section-girth (the perimeter of the convex hull of the section), breadths and
;;; depths section-extent, joint centres joint-pivot.

(require "body")

(defparameter *reference-measures*
  '((stature 175.6) (arm-span 181.4)
    (chest-girth 105.9) (chest-depth 25.4)
    (waist-girth 94.1) (waist-breadth 32.6)
    (hip-breadth 34.6) (buttock-depth 24.6)
    (crotch-height 84.6) (thigh-girth 62.5) (calf-girth 39.2) (foot-length 27.1)
    (neck-girth 39.8) (head-breadth 15.4) (head-length 20.0)
    (thigh-length 42.6) (shank-length 44.4) (upper-arm-length 28.4) (forearm-length 27.1)
    (volume-litres 80.0))
  "(measure reference) in cm (litres for the volume).")

(defparameter *reference-heights*
  '((nipple 129.1) (navel 105.7) (chin 152.0) (suprasternale 143.9))
  "Heights above the floor (cm) at which the girths are taken.")

(defun measure-ref-height (name) (second (assoc name *reference-heights*)))

(defun measure-distance (p q)
  (sqrt (reduce #'+ (mapcar (lambda (a b) (expt (- a b) 2)) p q))))

(defun measure-parts-without (solid words)
  "SOLID's parts whose names contain none of WORDS."
  (remove-if (lambda (p) (some (lambda (w) (search w p)) words)) (solid-parts solid)))

(defun measure-scan-max (fn from to step)
  "The largest value of FN over FROM, FROM + STEP, ... up to TO."
  (let ((best 0))
    (loop for z from from to to by step
          do (setf best (max best (funcall fn z))))
    best))

(defun measure-lowest (fn lo hi)
  "The lowest z in [LO, HI] where FN is true, by bisection, FN being true from there up."
  (dotimes (i 40 hi)
    (let ((mid (/ (+ lo hi) 2)))
      (if (funcall fn mid) (setf hi mid) (setf lo mid)))))

(defun measure-side-part (solid name)
  "The right side's part NAME (\"thigh\" -> \"right-thigh\") if SOLID has it, else NAME."
  (let ((right (format nil "right-~a" name)))
    (if (member right (solid-parts solid) :test #'string-equal) right name)))

(defun body-measures (body &key (level 2))
  "The list of (measure value) of BODY at rest, measured on its level-LEVEL surface, in the
order of *REFERENCE-MEASURES*."
  (let* ((s (subdivide body level))
         (bounds (solid-bounds s))
         (trunk (measure-parts-without s '("arm" "hand" "thigh" "shank" "foot" "head")))
         (no-arms (measure-parts-without s '("arm" "hand")))
         (thigh (measure-side-part s "thigh"))
         (shank (measure-side-part s "shank"))
         (foot (measure-side-part s "foot"))
         (pivot (lambda (j) (joint-pivot body j)))
         (nipple (measure-ref-height 'nipple))
         (navel (measure-ref-height 'navel))
         ;; the crotch: the lowest point of the trunk's faces (the legs and the bands that
         ;; join them left out), found by bisection below the navel
         (crotch (measure-lowest (lambda (z) (> (section-girth s z :level 0 :part trunk) 0))
                                 0 navel))
         (neck-z (/ (+ (measure-ref-height 'chin) (measure-ref-height 'suprasternale)) 2))
         (head-z0 (third (funcall pivot "neck")))
         (head-z1 (third (second bounds)))
         (ankle (funcall pivot "right-ankle")))
    (flet ((girth (z parts) (section-girth s z :level 0 :part parts))
           (extent (z parts) (section-extent s z :level 0 :part parts)))
      (list
       (list 'stature (third (second bounds)))
       (list 'arm-span (- (first (second bounds)) (first (first bounds))))
       (list 'chest-girth (girth nipple trunk))
       (list 'chest-depth (second (extent nipple trunk)))
       (list 'waist-girth (girth navel trunk))
       (list 'waist-breadth (first (extent navel trunk)))
       (list 'hip-breadth (measure-scan-max (lambda (z) (first (extent z no-arms))) (+ crotch 1) 100 1))
       (list 'buttock-depth (measure-scan-max (lambda (z) (second (extent z no-arms))) (+ crotch 1) 100 1))
       (list 'crotch-height crotch)
       (list 'thigh-girth (girth (- crotch 1) thigh))
       (list 'calf-girth (measure-scan-max (lambda (z) (girth z shank)) 20 50 1))
       (list 'foot-length (first (section-extent s (first ankle) :level 0 :axis :x :part foot)))
       (list 'neck-girth (girth neck-z "neck"))
       (list 'head-breadth (measure-scan-max (lambda (z) (first (extent z "head"))) head-z0 head-z1 0.5))
       (list 'head-length (measure-scan-max (lambda (z) (second (extent z "head"))) head-z0 head-z1 0.5))
       (list 'thigh-length (measure-distance (funcall pivot "right-hip") (funcall pivot "right-knee")))
       (list 'shank-length (measure-distance (funcall pivot "right-knee") ankle))
       (list 'upper-arm-length (measure-distance (funcall pivot "right-shoulder") (funcall pivot "right-elbow")))
       (list 'forearm-length (measure-distance (funcall pivot "right-elbow") (funcall pivot "right-wrist")))
       (list 'volume-litres (/ (solid-volume s) 1000))))))

(defun proportion-table (body &key (level 2))
  "The rows (measure value reference relative-difference) of BODY against the reference."
  (mapcar (lambda (m)
            (let ((ref (second (assoc (first m) *reference-measures*))))
              (list (first m) (second m) ref (/ (- (second m) ref) ref))))
          (body-measures body :level level)))

(defun print-proportion-table (body &key (level 2) (stream t) (tolerance 0.03) rows)
  "Print BODY's proportion table (or the ROWS PROPORTION-TABLE made): measure, value,
reference, difference in %, and * where the difference is over TOLERANCE. Returns the number
of measures within it."
  (let ((rows (or rows (proportion-table body :level level))) (within 0))
    (format stream "~&~18a ~9@a ~9@a ~8@a~%" "measure" "body" "reference" "diff %")
    (dolist (r rows)
      (let ((ok (<= (abs (fourth r)) tolerance)))
        (when ok (incf within))
        (format stream "~18a ~9,1f ~9,1f ~8,1f~a~%" (string-downcase (symbol-name (first r)))
                (second r) (third r) (* 100 (fourth r)) (if ok "" " *"))))
    (format stream "~d of ~d within ~,1f %~%" within (length rows) (* 100 tolerance))
    within))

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
  (let* ((b (make-body)) (rows (proportion-table b)))
    (is-equal (length *reference-measures*) (length rows))
    (is (every (lambda (r) (and (realp (second r)) (> (second r) 0))) rows))
    ;; the measures agree with the body's own figures where those are plain
    (is-near (third (second (solid-bounds (subdivide b 2)))) (second (assoc 'stature rows)) 1d-9)
    (is-near (/ (solid-volume (subdivide b 2)) 1000) (second (assoc 'volume-litres rows)) 1d-9)
    (is-near (measure-distance (joint-pivot b "right-hip") (joint-pivot b "right-knee"))
             (second (assoc 'thigh-length rows)) 1d-12)
    (let ((table (with-output-to-string (out) (print-proportion-table b :stream out :rows rows))))
      (format t "~a" table)
      (is (search "waist-girth" table)))))
