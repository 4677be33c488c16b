(defun h (x) (list 'global x)) (print (flet ((h (x) (if (> x 0) (h 0) 'unused))) (h 1)))
