(let ((l (list 1 2 3))) (incf (car l)) (incf (nth 2 l) 100) (decf (second l) 5) (print l))
