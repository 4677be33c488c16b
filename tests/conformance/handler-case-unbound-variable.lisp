(print (handler-case (symbol-value 'no-such-variable-here) (unbound-variable () 'unbound))) (print (handler-case (symbol-value 'no-such-var-2) (cell-error () 'cell)))
