(defun churn (n) (let ((keep nil)) (dotimes (i n) (let ((tmp (list i i i))) (when (= 0 (mod i 10000)) (push (car tmp) keep)))) keep)) (print (length (churn 200000))) (print (first (churn 200000)))
