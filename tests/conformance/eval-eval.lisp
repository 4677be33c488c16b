(print (eval '(+ 1 2))) (print (eval (list 'car ''(a b)))) (defvar *ev* 5) (print (eval '*ev*))
