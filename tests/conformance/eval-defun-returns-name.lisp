(print (defun foo () 1)) (print (foo))
