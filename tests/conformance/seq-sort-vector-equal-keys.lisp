(print (sort (vector '(1 . a) '(0 . b) '(1 . c) '(0 . d) '(1 . e) '(0 . f)) #'< :key #'car))
(print (sort (vector 'b 'a 'c 'a 'b) #'string<))
