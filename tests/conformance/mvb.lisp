(multiple-value-bind (a b c) (values 1 2) (print (list a b c))) (multiple-value-bind (q r) (floor 17 5) (print (list q r)))
