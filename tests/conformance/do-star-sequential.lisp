(print (do* ((a 1 (+ a 1)) (b a a)) ((> a 3) (list a b))))
