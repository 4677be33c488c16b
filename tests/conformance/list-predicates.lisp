(print (list (null nil) (null '(1)) (atom 1) (atom '(1)) (consp '(1)) (consp nil) (listp nil) (listp 1)))
