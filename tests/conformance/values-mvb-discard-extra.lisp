(multiple-value-bind (a) (values 1 2 3) (print a)) (print (multiple-value-list (multiple-value-bind (a b) (values 1 2) (values b a))))
