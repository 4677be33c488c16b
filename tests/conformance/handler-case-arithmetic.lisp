(print (handler-case (/ 5 0) (arithmetic-error () 'arith))) (print (handler-case (/ 5 0) (division-by-zero (c) (typep c 'arithmetic-error))))
