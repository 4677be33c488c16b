(print (flet ((double (x) (* 2 x)) (triple (x) (* 3 x))) (list (double 4) (triple 4))))
