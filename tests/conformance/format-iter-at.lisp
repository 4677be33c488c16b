(format t "~@{~a~^-~}~%" 1 2 3)
(format t "~@{<~a ~a>~}~%" 'a 1 'b 2)
(format t "~:@{~a/~a ~}~%" '(1 2) '(3 4))
