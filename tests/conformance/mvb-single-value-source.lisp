(multiple-value-bind (a b) 5 (print (list a b))) (multiple-value-bind (a b) (car '(1)) (print (list a b)))
