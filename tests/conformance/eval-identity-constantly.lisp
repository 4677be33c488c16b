(print (identity 'x)) (print (mapcar #'identity '(1 2 3)))
