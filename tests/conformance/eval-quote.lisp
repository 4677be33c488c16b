(print '(a b c)) (print 'sym) (print ''a) (print '(1 . 2)) (print (quote (nested (list))))
