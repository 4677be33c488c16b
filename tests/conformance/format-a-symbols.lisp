(format t "~a ~s ~a ~s ~a ~s~%" t t :key :key nil nil)
(format t "~a ~s~%" '|Mixed Case| '|Mixed Case|)
