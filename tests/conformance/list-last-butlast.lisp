(print (last '(1 2 3))) (print (last '(1 2 3) 2)) (print (last nil)) (print (butlast '(1 2 3))) (print (butlast '(1 2 3) 2)) (print (butlast '(1) 5))
