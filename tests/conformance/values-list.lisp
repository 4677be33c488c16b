(print (multiple-value-list (values-list '(a b c)))) (print (values-list nil))
