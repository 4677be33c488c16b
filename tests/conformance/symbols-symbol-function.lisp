(defun sq (x) (* x x)) (print (funcall (symbol-function 'sq) 5)) (setf (symbol-function 'sq2) #'sq) (print (sq2 6))
