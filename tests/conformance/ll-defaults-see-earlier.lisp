(defun f (a &optional (b (* a 10)) &key (c (+ a b))) (list a b c)) (print (f 1)) (print (f 1 2)) (print (f 1 2 :c 0))
