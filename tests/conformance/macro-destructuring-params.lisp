(defmacro with-pair ((a b) pair &body body) `(let ((,a (car ,pair)) (,b (cdr ,pair))) ,@body)) (print (with-pair (x y) '(1 . 2) (+ x y)))
