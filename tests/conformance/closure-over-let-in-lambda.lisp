(defun mk () (let ((acc nil)) (list (lambda (x) (push x acc)) (lambda () acc)))) (let ((p (mk))) (funcall (first p) 1) (funcall (first p) 2) (print (funcall (second p))))
