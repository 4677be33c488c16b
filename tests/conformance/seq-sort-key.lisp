(print (sort (list '(b . 2) '(a . 3) '(c . 1)) #'< :key #'cdr))
(print (sort (list '(b . 2) '(a . 3) '(c . 1)) #'string< :key #'car))
(print (sort (vector "ccc" "a" "bb") #'< :key #'length))
(print (sort (list -3 2 -1) #'< :key #'abs))
