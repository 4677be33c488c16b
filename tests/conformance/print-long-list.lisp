(let ((x nil)) (dotimes (i 20) (push i x)) (print x))
