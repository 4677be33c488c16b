;; IF: test after the operator, the branches under it on lines of their own
(print '(if a b c))
(print '(if a b))
(print '(if (and (> x 0) (< x 10)) (progn (print x) (incf x)) (decf x)))
(print '(list (if a b c) (if d e f)))
(print '(if))
(print '(if a))
