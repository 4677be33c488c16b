(destructuring-bind (a b c) '(1 2 3) (print (list c b a)))
