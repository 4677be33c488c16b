(defun two () (values 1 2)) (print (multiple-value-list (list (two)))) (print (multiple-value-list (progn (two) 3)))
