(print (cons 1 2)) (print (cons 1 '(2))) (print (car '(a b))) (print (cdr '(a b))) (print (car nil)) (print (cdr nil))
