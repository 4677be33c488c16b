(print (handler-case (* 1d300 1d300) (floating-point-overflow () 'overflow)))
(print (handler-case (exp 1000.0) (floating-point-overflow () 'overflow)))
(print (handler-case (+ 1.7976931348623157d308 1.7976931348623157d308) (arithmetic-error () 'arith)))
(print (handler-case (expt 10.0 400) (floating-point-overflow () 'overflow)))
