(print ''a) (print '#'car) (print '(quote a b)) (print '(function)) (print '(1 'x #'y))
