(print (count 2 #(2 1 2 1 2) :from-end t))
(print (count-if #'plusp '(1 -1 2 -2) :key #'-))
(print (count #\Space "a b  c"))
