(print (reverse '(1 2 3))) (print (reverse nil)) (let ((l (list 1 2 3))) (print (nreverse l)))
