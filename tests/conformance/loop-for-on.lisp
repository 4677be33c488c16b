(print (loop for x on '(1 2 3) collect x))
(print (loop for x on '(1 2 3 4 5) by #'cddr collect (car x)))
(print (loop for (a b) on '(1 2 3 4) collect (list a b)))
