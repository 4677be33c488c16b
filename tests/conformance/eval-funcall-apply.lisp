(print (funcall #'+ 1 2 3)) (print (apply #'+ 1 2 '(3 4))) (print (apply 'list '(a b))) (print (funcall (lambda (x y) (- x y)) 10 3))
