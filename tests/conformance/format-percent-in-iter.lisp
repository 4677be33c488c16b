(format t "~{~a~%~}" '(line1 line2 line3))
(format t "~{~&~a~}~%" '(x y))
