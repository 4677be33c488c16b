(print (mapcar #'1+ '(1 2 3))) (print (mapcar #'+ '(1 2 3) '(10 20))) (print (mapcar #'list '(a b) '(1 2) '(x y)))
