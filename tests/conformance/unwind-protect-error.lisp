(print (handler-case (unwind-protect (error "oops") (princ "cleanup-ran ")) (error () 'handled)))
