(let ((a (list 1 2)) (b (list 3))) (print (nconc a b)) (print a)) (print (nconc nil (list 1) nil (list 2)))
