(defun documented (x) "Doubles X." (* 2 x)) (print (documented 4)) (print (documentation 'documented 'function))
