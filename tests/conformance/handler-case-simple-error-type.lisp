(print (handler-case (error "plain") (simple-error () 'simple))) (print (handler-case (error "plain") (condition () 'condition)))
