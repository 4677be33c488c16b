(print (mapcar (lambda (l) (mapcar (lambda (x) (* x x)) l)) '((1 2) (3 4))))
