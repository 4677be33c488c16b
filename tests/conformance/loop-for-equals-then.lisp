(print (loop for x = 1 then (* 2 x) repeat 6 collect x))
(print (loop repeat 4 for x = 10 then (- x 3) collect x))
(print (loop for x in '(1 2 3) for y = (* x 10) collect y))
(print (loop for a = 0 then b and b = 1 then (+ a b) repeat 10 collect a))
