;; CASE, ECASE, TYPECASE: clauses on lines of their own when the form does not fit
(print '(case x (1 'one) (2 'two)))
(print '(case x ((1 2 3) 'small-number) ((4 5 6) 'medium-number) (otherwise 'large-number-or-other)))
(print '(ecase key (:alpha (do-alpha 1 2 3)) (:beta (do-beta 4 5 6)) ((:gamma :delta) (do-gamma 7 8 9))))
(print '(typecase x (integer (print "an integer") x) (string (print "a string") (length x)) (t nil)))
(print '(case x (nil 1) (t 2)))
