(print (print 5))
(print (prin1 'x))
(print (princ "s"))
