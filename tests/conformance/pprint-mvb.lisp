;; MULTIPLE-VALUE-BIND and DESTRUCTURING-BIND
(print '(multiple-value-bind (q r) (floor 17 5) (list q r)))
(print '(multiple-value-bind (quotient remainder) (floor some-big-number some-divisor) (print quotient) (print remainder)))
(print '(destructuring-bind (a b &optional c) (list 1 2) (list a b c)))
(print '(destructuring-bind (first-thing second-thing &rest others) (get-the-list-of-things now) (print first-thing) others))
