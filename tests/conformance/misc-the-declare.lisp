(defun f (x) (declare (ignore x)) (the integer 5)) (print (f 1)) (print (let ((y 2)) (declare (type integer y)) (* y 3)))
