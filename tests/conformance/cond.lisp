(defun classify (n) (cond ((< n 0) 'negative) ((= n 0) 'zero) ((< n 10) 'small) (t 'large))) (print (mapcar #'classify '(-5 0 5 50)))
