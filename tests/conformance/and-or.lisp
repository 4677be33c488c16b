(print (and)) (print (or)) (print (and 1 2 3)) (print (and 1 nil 3)) (print (or nil 2 3)) (print (or nil nil))
