(defvar *x* 1) (print (let* ((*x* (+ *x* 1)) (y *x*)) (list *x* y))) (print *x*)
