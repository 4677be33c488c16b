(print (intersection '(1 1 2) '(1 2)))
(print (union '(1 1) '(2)))
(print (set-difference '(1 1 2 3) '(2)))
(print (intersection nil '(1)))
