(print (handler-case (handler-case (error "first") (error (c) (error "second: ~a" c))) (error (c) (princ-to-string c))))
