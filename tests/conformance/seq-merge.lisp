(print (merge 'list (list 1 3 5) (list 2 4 6) #'<))
(print (merge 'list (list 1 2) nil #'<))
(print (merge 'list (list '(1 . a)) (list '(1 . b)) #'< :key #'car))
