(multiple-value-bind (v c) (ignore-errors (error "boom")) (print v) (print (typep c 'error)) (print (princ-to-string c)))
