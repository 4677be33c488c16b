(print (funcall #'(lambda (x) (list x x)) 'y)) (print (mapcar #'(lambda (p) (car p)) '((1 . 2) (3 . 4))))
