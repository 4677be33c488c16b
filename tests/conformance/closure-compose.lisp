(defun compose (f g) (lambda (x) (funcall f (funcall g x)))) (print (funcall (compose #'car #'cdr) '(1 2 3)))
