(print (apply #'+ (let ((l nil)) (dotimes (i 1000 l) (push i l))))) (print (apply #'max 1 2 '(7 3)))
