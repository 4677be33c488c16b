;; vectors fill like lists, continuation lines under the first element
(print (make-array 40 :initial-element 7))
(print (make-array 30 :initial-element "abc"))
(print (vector (make-array 30 :initial-element 1) (make-array 30 :initial-element 2)))
(print (vector))
(print (vector 1 2 3))
