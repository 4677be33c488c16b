(print ((lambda (x y) (* x y)) 6 7)) (print ((lambda (&rest r) r) 1 2 3))
