(print (handler-case (car 'x) (error (c) (typep c 'type-error)))) (print (handler-case (error "s") (error (c) (type-of c))))
