(print '#'car)
(print (car '#'car))
(print (funcall #'+ 1 2))
(print '(mapcar #'car x))
