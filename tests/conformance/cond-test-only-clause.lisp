(print (cond ((+ 1 2)) (t 'no))) (print (cond (nil 1))) (print (cond))
