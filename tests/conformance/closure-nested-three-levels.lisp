(defun f (a) (lambda (b) (lambda (c) (list a b c)))) (print (funcall (funcall (f 1) 2) 3))
