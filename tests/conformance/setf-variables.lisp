(let ((a 1) (b 2)) (setf a 10 b (+ a 5)) (print (list a b)))
