(defconstant +k+ 42) (print +k+) (print (+ +k+ 1))
