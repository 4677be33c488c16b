(defun f (x) (let ((y x)) (if y (progn (values y 'a)) (values 'none 'b)))) (print (multiple-value-list (f 1))) (print (multiple-value-list (f nil)))
