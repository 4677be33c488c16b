;; a data list longer than a line is filled: as many elements per line as fit
(print (loop for i below 40 collect i))
(print (loop for i below 100 collect (* i i)))
(print (loop for i below 30 collect (list i (* i i))))
