(print (locally (declare (special zz)) 1)) (print (eval-when (:compile-toplevel :load-toplevel :execute) 2))
