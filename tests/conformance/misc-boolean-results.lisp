(print (not nil)) (print (not 5)) (print (null 'x)) (print (eq (not nil) t))
