(destructuring-bind (a . b) '(1 2 3) (print (list a b))) (destructuring-bind (a b . c) '(1 2) (print (list a b c)))
