;; FLET and LABELS: each definition with its body on a new line
(print '(flet ((f (x) (* x 2))) (f 3)))
(print '(labels ((f (x) (if (= x 0) 1 (* x (f (- x 1))))) (g (y) (f y))) (g 10) (g 20)))
(print '(flet ((f (x) x))))
(print '(flet ((f (x)) (g ())) (f 1)))
