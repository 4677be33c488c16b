(defun fact (n) (if (<= n 1) 1 (* n (fact (- n 1))))) (print (fact 10)) (print (fact 20))
