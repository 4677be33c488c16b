(print (apply #'max '(3 9 2))) (print (apply #'append '((1) (2) (3))))
