(print (catch 'done (handler-case (unwind-protect (error "e") (throw 'done 'cleanup-threw)) (error () 'handled))))
