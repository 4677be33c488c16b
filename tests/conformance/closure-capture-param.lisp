(defun adder (n) (lambda (x) (+ x n))) (print (mapcar (adder 10) '(1 2 3)))
