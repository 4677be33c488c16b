(print (prin1-to-string '(a "b" #\c))) (print (princ-to-string '(a "b" #\c)))
