;; LAMBDA, FUNCTION and QUOTE
(print '(lambda (x) (* x x)))
(print '(lambda (alpha beta &optional gamma &key delta epsilon) (list alpha beta gamma delta epsilon zeta)))
(print '#'car)
(print '(function (lambda (x) x)))
(print ''a)
(print '(quote a b))
(print '(quote))
(print '(quote (1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31)))
