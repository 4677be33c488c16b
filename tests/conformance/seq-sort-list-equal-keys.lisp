(print (sort (list '(2 . a) '(1 . b) '(2 . c) '(1 . d) '(2 . e) '(1 . f)) #'< :key #'car))
(print (sort (list '(1 . a) '(1 . b) '(1 . c) '(1 . d) '(1 . e) '(1 . f) '(1 . g) '(1 . h) '(1 . i)) #'< :key #'car))
