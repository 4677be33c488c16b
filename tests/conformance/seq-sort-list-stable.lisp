(print (sort (list "b1" "a1" "b2" "a2" "b3" "a3") #'char< :key (lambda (s) (char s 0))))
(print (sort (list 3 1 4 1 5 9 2 6 5 3 5) #'<))
(print (sort (list 1.5 1 0.5 2) #'<))
