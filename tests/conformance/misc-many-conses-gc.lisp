(defun churn (n) (let ((keep nil)) (dotimes (i n) (let ((tmp (list i i i))) (when (= 0 (mod i 1000)) (push (car tmp) keep)))) keep)) (print (length (churn 20000))) (print (first (churn 20000)))
