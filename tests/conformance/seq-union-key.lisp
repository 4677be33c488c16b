(print (union '((a . 1) (b . 2)) '((b . 3) (c . 4)) :key #'car))
(print (union '((a . 1)) '((b . 3) (a . 4) (c . 5)) :key #'car))
(print (nunion (list 1 2 3) (list 2 5)))
