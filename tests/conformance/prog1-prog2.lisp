(print (prog1 1 2 3)) (print (prog2 1 2 3)) (let ((x 1)) (print (prog1 x (setq x 2))) (print x))
