(defvar *unbound-var*) (print (boundp '*unbound-var*)) (defvar *bound-var* 1) (print (boundp '*bound-var*)) (print (symbol-value '*bound-var*))
