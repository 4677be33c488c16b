(defun f (a &optional (g (lambda () a))) (funcall g)) (print (f 1)) (print (f 1 (lambda () 2)))
