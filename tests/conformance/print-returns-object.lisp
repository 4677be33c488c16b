(print (print 'x)) (print (prin1 '(1 2))) (terpri) (print (princ "s"))
