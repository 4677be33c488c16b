;; nested data lists: inner lists stay whole when they fit, break inside when not
(print '((alpha beta gamma delta) (epsilon zeta eta theta) (iota kappa lambda mu) (nu xi omicron pi) (rho sigma tau upsilon)))
(print (list (loop for i below 30 collect i) (loop for i below 30 collect (* 2 i))))
(defun nest (n) (if (= n 0) nil (list n (nest (- n 1)))))
(print (nest 45))
(print (list 1 (list 2 (list 3 (loop for i below 25 collect i) 4) 5) 6))
