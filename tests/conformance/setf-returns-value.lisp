(let ((l (list 1))) (print (setf (car l) 9)) (print (let (x) (setf x 3))))
