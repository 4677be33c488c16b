(let ((x 5)) (incf x) (print x) (incf x 10) (print x) (decf x) (print x) (decf x 3) (print x))
