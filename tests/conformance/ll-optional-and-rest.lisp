(defun f (a &optional (b 'bee) &rest r) (list a b r)) (print (f 1)) (print (f 1 2 3 4))
