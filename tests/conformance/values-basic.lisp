(print (multiple-value-list (values 1 2 3))) (print (multiple-value-list (values))) (print (values 1 2))
