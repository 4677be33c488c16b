(handler-case (error "fmt ~a ~a" 1 2) (simple-error (c) (print (simple-condition-format-control c)) (print (simple-condition-format-arguments c))))
