(print (member 1 '(1 1 2 1) :test-not #'eql))
(print (member-if (lambda (x) (> x 10)) '(5 15 25)))
(print (member nil '(a nil b)))
