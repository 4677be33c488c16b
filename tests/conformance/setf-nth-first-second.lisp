(let ((l (list 1 2 3 4))) (setf (nth 2 l) 'c) (setf (first l) 'a) (setf (second l) 'b) (print l))
