(defun f (n) (if (= n 0) 1 (+ 1 (/ 1 (f (- n 1))))))
(print (f 10))
(print (float (f 10) 1.0))
