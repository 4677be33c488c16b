(defun f (a &rest more) (list a more)) (print (f 1)) (print (f 1 2 3))
