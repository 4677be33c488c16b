(let ((s "1 (2 3) four") (pos 0) (out nil))
  (loop
    (multiple-value-bind (x p) (read-from-string s nil :eof :start pos)
      (when (eq x :eof) (return))
      (push x out)
      (setq pos p)))
  (print (reverse out)))
