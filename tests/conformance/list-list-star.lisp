(print (list 1 2 3)) (print (list)) (print (list* 1 2 '(3 4))) (print (list* 1 2)) (print (list* 'a))
