(print (handler-case (handler-case (error "inner") (type-error () 'wrong)) (error () 'outer-caught)))
