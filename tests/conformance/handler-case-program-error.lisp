(defun one-arg (x) x) (print (handler-case (funcall #'one-arg 1 2) (program-error () 'wrong-count)))
