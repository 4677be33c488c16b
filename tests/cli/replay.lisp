;; Runs the conformance programs named in *args* (file names in the current folder) one
;; after another in this one process, as tests/cli/replay.sh asks: each program's standard
;; output is captured in a string and compared with the .out file beside it, and one line
;; "PASS NAME" or "FAIL NAME" is printed for each, then "N passed, M failed". An error that
;; ends a program ends it as it would end a script (its output so far is compared), and is
;; written to *error-output*. Between programs what a program defined goes, so that the next
;; one starts as in a fresh process: the symbols that are new since the start lose their
;; value, function and properties, the older ones get back their value and function, and
;; *random-state* starts again from the state it had at the start.
(defun replay-slurp (path)
  (with-open-file (s path)
    (with-output-to-string (o)
      (loop for c = (read-char s nil nil) while c do (write-char c o)))))
(defvar *replay-start* (make-hash-table :test 'eq))
(defvar *replay-random* (make-random-state nil))
(defun replay-snapshot ()
  (dolist (s (apropos-list ""))
    (setf (gethash s *replay-start*)
          (list (boundp s) (and (boundp s) (ignore-errors (symbol-value s)))
                (and (fboundp s) (ignore-errors (symbol-function s)))))))
(defun replay-reset ()
  (dolist (s (apropos-list ""))
    (let ((was (gethash s *replay-start*)))
      (cond (was
             (when (and (first was) (not (eq (symbol-value s) (second was))))
               (setf (symbol-value s) (second was)))
             (when (and (third was) (not (eq (ignore-errors (symbol-function s)) (third was))))
               (setf (symbol-function s) (third was))))
            (t
             (when (boundp s) (ignore-errors (makunbound s)))
             (when (fboundp s) (ignore-errors (fmakunbound s)))
             (loop for (k) on (symbol-plist s) by #'cddr do (setf (get s k) nil))))))
  (setf *random-state* (make-random-state *replay-random*)))
(defun replay (files)
  (let ((pass 0) (fail 0))
    (dolist (f files)
      (let* ((exp (replay-slurp (concatenate 'string (subseq f 0 (- (length f) 5)) ".out")))
             (got (with-output-to-string (*standard-output*)
                    (handler-case (load f)
                      (error (c) (format *error-output* "~a: ~a~%" f c))))))
        (replay-reset)
        (if (string= exp got)
            (progn (incf pass) (format t "PASS ~a~%" f))
            (progn (incf fail) (format t "FAIL ~a~%" f)))))
    (format t "~d passed, ~d failed~%" pass fail)))
(replay-snapshot)
(replay *args*)
