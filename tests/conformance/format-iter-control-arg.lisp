(format t "~{~}~%" "~a+" '(1 2))
(format t "~@{~}~%" "<~a>" 5)
