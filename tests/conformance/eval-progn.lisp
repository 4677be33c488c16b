(print (progn 1 2 3)) (print (progn)) (let ((x 0)) (print (progn (setq x 5) (* x 2))))
