(print (reduce #'+ '((a . 1) (b . 2) (c . 3)) :key #'cdr))
(print (reduce #'+ '(1 2 3 4 5) :start 1 :end 3))
(print (reduce #'list #(1 2 3 4 5) :start 2 :from-end t))
(print (reduce #'+ '((1) (2)) :key #'car :initial-value 10))
