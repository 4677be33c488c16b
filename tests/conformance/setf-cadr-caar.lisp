(let ((l (list (list 1 2) 3 4))) (setf (caar l) 'x) (setf (cadr l) 'y) (setf (cddr l) nil) (print l))
