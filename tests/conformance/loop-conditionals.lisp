(print (loop for x in '(1 2 3 4 5) when (oddp x) collect x))
(print (loop for x in '(1 2 3 4 5) unless (oddp x) collect x))
(print (loop for x in '(1 2 3 4 5) if (> x 2) collect x and collect (- x)))
(print (loop for x in '(1 2 3 4) when (evenp x) collect x else collect (list x)))
(print (loop for x in '(1 2 3 4 5 6)
             when (evenp x) when (> x 2) collect x end
             else collect 'odd))
