(print (loop for x in '(1.5 2.5 0.5) maximize x))
(print (loop for x in '(3 1.5) minimize x))
(print (loop for x in '((a 3) (b 7)) maximize (second x)))
