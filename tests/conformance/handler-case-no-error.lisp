(print (handler-case (+ 1 2) (error () 'failed)))
