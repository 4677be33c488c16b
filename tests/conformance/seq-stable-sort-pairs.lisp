(print (stable-sort (list '(1 . a) '(0 . b) '(1 . c) '(0 . d) '(1 . e)) #'< :key #'car))
(print (stable-sort (vector '(1 . a) '(0 . b) '(1 . c) '(0 . d) '(1 . e)) #'< :key #'car))
(print (stable-sort (list "bb" "a" "cc" "d" "ee") #'< :key #'length))
(print (stable-sort (vector 3 1 2) #'<))
