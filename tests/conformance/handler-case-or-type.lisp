(print (handler-case (car 1) ((or division-by-zero type-error) () 'either)))
