(print (assert (= 1 1))) (print (handler-case (assert (= 1 2)) (error () 'assertion-failed)))
