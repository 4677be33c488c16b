(print (mapc #'princ '(1 2 3))) (print (maplist #'identity '(1 2 3))) (print (mapcan (lambda (x) (if (evenp x) (list x x) nil)) '(1 2 3 4)))
