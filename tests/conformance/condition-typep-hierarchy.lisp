(handler-case (/ 1 0) (error (c) (print (list (typep c 'division-by-zero) (typep c 'arithmetic-error) (typep c 'error) (typep c 'condition) (typep c 'type-error)))))
