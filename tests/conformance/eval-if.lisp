(print (if t 1 2)) (print (if nil 1 2)) (print (if nil 1)) (print (if 0 'zero-is-true 'no)) (print (if '() 'a 'b))
