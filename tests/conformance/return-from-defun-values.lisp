(defun f () (return-from f (values 1 2)) 3) (print (multiple-value-list (f)))
