(defun mk (i) (lambda () (* i i))) (let ((fs nil)) (dotimes (i 1000) (push (mk i) fs)) (dotimes (i 100000) (cons i i)) (print (funcall (car fs))) (print (funcall (car (last fs)))))
