(print (handler-case (error "Value ~a is bad" 42) (error (c) (format nil "~a" c))))
