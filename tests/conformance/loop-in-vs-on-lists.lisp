(print (loop for tail on '(1 2 3) sum (length tail)))
(print (loop for (x . y) on '(1 2 3) collect (cons x y)))
(print (loop for x in '(1 2 3) for prev = nil then x collect (list prev x)))
