(print (when t 1 2)) (print (when nil 1)) (print (unless nil 3)) (print (unless t 3))
