(print (signal "nothing handles this")) (print (handler-case (signal 'simple-condition) (condition () 'caught)))
