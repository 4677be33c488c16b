(defun make-counter () (let ((n 0)) (lambda () (setq n (+ n 1))))) (let ((c1 (make-counter)) (c2 (make-counter))) (funcall c1) (funcall c1) (print (list (funcall c1) (funcall c2))))
