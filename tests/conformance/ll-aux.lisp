(defun f (a &aux (b (* a 2)) c) (list a b c)) (print (f 5))
