(print (multiple-value-call #'list (values 1 2) 3 (values 4 5))) (print (multiple-value-call #'+ (floor 7 2)))
