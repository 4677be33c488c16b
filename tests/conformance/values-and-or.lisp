(print (multiple-value-list (or nil (values 1 2)))) (print (multiple-value-list (and t (values 3 4)))) (print (multiple-value-list (or (values 5 6) nil)))
