(defun f (a &optional b (c 10) (d (+ a c) d-p)) (list a b c d d-p)) (print (f 1)) (print (f 1 2)) (print (f 1 2 3)) (print (f 1 2 3 4))
