;; COND, AND, OR are laid out as calls
(print '(cond ((> x 0) 'positive) ((< x 0) 'negative) (t 'zero)))
(print '(cond ((> x 100000) (print "a very large number indeed") 'large) ((< x 0) (print "negative") 'negative) (t 'zero)))
(print '(and (numberp x) (> x 0) (< x 1000000000) (evenp x) (not (zerop (mod x 3))) (oddp (floor x 2))))
(print '(or a b))
