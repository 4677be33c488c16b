(print (loop for (a nil c) in '((1 2 3) (4 5 6)) collect (list a c)))
(print (loop for ((a b) c) in '(((1 2) 3)) collect (+ a b c)))
(print (loop for (a . rest) in '((1 2 3) (4)) collect rest))
