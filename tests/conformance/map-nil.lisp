(print (map nil #'print '(1 2)))
(terpri)
(let ((sum 0)) (map nil (lambda (x) (setq sum (+ sum x))) #(1 2 3)) (print sum))
(terpri)
