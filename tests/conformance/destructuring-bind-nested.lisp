(destructuring-bind (a (b (c d)) &rest e) '(1 (2 (3 4)) 5 6) (print (list a b c d e)))
