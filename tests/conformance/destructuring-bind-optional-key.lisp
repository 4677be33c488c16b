(destructuring-bind (a &optional (b 'dflt) &key k) '(1) (print (list a b k))) (destructuring-bind (a &optional b &key k) '(1 2 :k 3) (print (list a b k)))
