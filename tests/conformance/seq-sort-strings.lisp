(print (sort (list "banana" "Apple" "cherry" "apple") #'string<))
(print (sort (list "banana" "Apple" "cherry" "apple") #'string-lessp))
(print (sort (list 'c 'a 'b) #'string< :key #'symbol-name))
