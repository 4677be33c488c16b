(defun f (&rest all &key x y) (list all x y)) (print (f :x 1 :y 2)) (print (f))
