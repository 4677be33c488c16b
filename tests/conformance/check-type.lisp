(let ((x 5)) (check-type x integer) (print 'ok)) (print (handler-case (let ((x "s")) (check-type x integer)) (type-error () 'bad-type)))
