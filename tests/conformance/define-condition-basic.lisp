(define-condition my-error (error) ()) (print (handler-case (error 'my-error) (my-error () 'mine))) (print (handler-case (error 'my-error) (error () 'as-error)))
