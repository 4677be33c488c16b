(print (handler-case (destructuring-bind (a b) '(1) (list a b)) (error () 'too-few)))
