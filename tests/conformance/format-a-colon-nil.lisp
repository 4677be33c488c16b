(format t "~a ~:a ~:a~%" nil nil '(1))
