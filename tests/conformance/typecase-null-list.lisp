(defun k (x) (typecase x (null 'null) (list 'list))) (print (list (k nil) (k '(1))))
