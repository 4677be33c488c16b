(dotimes (i 11)
  (let ((x (expt 10.0 (- i 5))))
    (format t "~e ~,2e ~10,3e|~%" x x x)))
