(print (do ((a 1 b) (b 2 a) (n 0 (+ n 1))) ((= n 3) (list a b))))
