(print '(list 'a #'car))
(print '(f '(1 2) #'(lambda (x) x)))
