(print '(a . b)) (print '(a b . c)) (print (cons 'x (cons 'y 'z))) (print '((a . 1) (b . 2)))
