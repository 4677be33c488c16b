(print nil) (print '()) (print '(nil)) (print (list nil 'nil '())) (princ nil) (terpri)
