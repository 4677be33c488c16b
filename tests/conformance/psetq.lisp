(let ((a 1) (b 2)) (psetq a b b a) (print (list a b)))
