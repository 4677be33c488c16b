(defun kind (x) (typecase x (integer 'int) (float 'flt) (string 'str) (symbol 'sym) (cons 'cons) (t 'other))) (print (mapcar #'kind (list 1 1.5 "s" 'a '(1) #\c)))
