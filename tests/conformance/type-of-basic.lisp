(print (type-of 'a)) (print (type-of 1.5)) (print (type-of 1/2)) (print (type-of '(1))) (print (type-of nil)) (print (type-of :k)) (print (type-of -5))
