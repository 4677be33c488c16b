;;; The volume rule beyond the paper: with *volume-level* K (1, 2, 3) posing holds the volume
;;; of the whole level-K surface, on the arm of the body (whose joint regions share faces:
;;; the elbow's reaches the shoulder's control plate) and on the whole body (whose chest and
;;; pelvis are branched), in the everyday poses.

(require "body")

(defun rel (a b) (abs (/ (- a b) b)))

(defun surface-volume (s level) (solid-volume (subdivide s level)))

;; the ten everyday poses: *EVERYDAY-POSES* of the body library

(deftest the-arm-keeps-its-whole-level-k-volume ()
  (dolist (level '(1 2 3))
    (let* ((*volume-level* level)
           (arm (make-arm))
           (v0 (surface-volume arm level)))
      (dolist (deg '(45 90 135))
        (pose arm (list (list "right-elbow" :z deg)))
        (let ((change (rel (surface-volume arm level) v0)))
          (format t "~&arm, volume level ~a, elbow ~a: whole level-~a change ~,2e~%" level deg level change)
          (is (< change 1d-9))))
      ;; the shoulder and the wrist too, with the elbow
      (pose arm '(("right-shoulder" :y 60) ("right-elbow" :z 100) ("right-wrist" :y 40)))
      (is (< (rel (surface-volume arm level) v0) 1d-9)))))

(deftest the-paper-rule-does-not-hold-the-surface ()
  ;; level 0 holds the control polyhedron, not the subdivided surface: the rule above is
  ;; what makes the difference
  (let* ((*volume-level* 0) (arm (make-arm)) (v0 (surface-volume arm 2)) (p0 (solid-volume arm)))
    (pose arm '(("right-elbow" :z 90)))
    (is (< (rel (solid-volume arm) p0) 1d-9))
    (is (> (rel (surface-volume arm 2) v0) 1d-4))))

(deftest a-joints-zone-is-what-it-holds ()
  ;; at level K the joint's held volume is its zone's: the same posed as at rest
  (let* ((*volume-level* 2) (arm (make-arm)))
    (pose arm '(("right-elbow" :z 90)))
    (dolist (j (solid-joints arm))
      (is (< (rel (joint-region-volume arm j) (joint-region-volume arm j :rest t)) 1d-9)))
    ;; the zones with the rigid rest sum to the whole: bending changes each zone alone
    (is (> (joint-region-volume arm "right-elbow" :rest t) 100))))

(deftest the-knee-keeps-the-whole-body-volume ()
  (dolist (level '(1 2 3))
    (let* ((*volume-level* level) (b (make-body)) (v0 (surface-volume b level)))
      (dolist (deg '(45 90 135))
        (pose b (list (list "right-knee" :x (- deg)) (list "left-elbow" :z (- deg))))
        (let ((change (rel (surface-volume b level) v0)))
          (format t "~&body, volume level ~a, knee and elbow ~a: whole level-~a change ~,2e~%" level deg level change)
          (is (< change 1d-9)))))))

(deftest the-body-keeps-its-volume-in-every-everyday-pose ()
  (dolist (level '(1 2 3))
    (let* ((*volume-level* level) (b (make-body)) (v0 (surface-volume b level)))
      (dolist (p *everyday-poses*)
        (reset-pose b)
        (is (pose b (second p)))
        (let ((change (rel (surface-volume b level) v0)))
          (format t "~&body, volume level ~a, ~a: whole level-~a change ~,2e~%" level (first p) level change)
          (is (< change 1d-9)))))))
