;; DECLARE spreads its specifiers; quote forms inside lists
(print '(defun f (x) (declare (ignore x)) nil))
(print '(declare (ignore a) (special b)))
(print '(declare (function f)))
(print '(a 'b #'c (quote d e) (function)))
(print '(list 'alpha-beta-gamma 'delta-epsilon-zeta 'eta-theta-iota 'kappa-lambda-mu 'nu-xi-omicron))
(print '#'(lambda (x) (if x (print "a long string that makes this break somewhere") (print "other"))))
