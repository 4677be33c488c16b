(defun two () (values 'x 'y)) (defun wrap () (two)) (print (multiple-value-list (wrap)))
