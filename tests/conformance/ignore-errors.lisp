(print (ignore-errors (+ 1 2))) (print (ignore-errors (error "x"))) (print (typep (second (multiple-value-list (ignore-errors (car 5)))) 'type-error))
