(print (loop for x in '((a . 1) nil (b . 2)) when x collect (car x)))
(print (loop for x in '(1 2 3) when (and (> x 1) (* x 10)) collect it))
(print (loop for x in '(1 2 3 4) when (and (> x 2) x) return it))
