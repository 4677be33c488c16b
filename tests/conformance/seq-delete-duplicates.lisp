(print (delete-duplicates (list 1 2 1 3 2)))
(print (delete-duplicates (list 'a 'b 'a) :from-end t))
(print (delete-duplicates (vector 1 1 2)))
