(print (let ((sum 0)) (dolist (x '(1 2 3) sum) (setq sum (+ sum x)))))
