(defun f (&key a) a) (print (f :a 1 :a 2))
