(print (loop for i from 1 to 3 collect (format nil "item-~a" i)))
(print (loop for s in '("a" "b") append (list s s)))
