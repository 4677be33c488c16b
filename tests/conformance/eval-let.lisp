(print (let ((a 1) (b 2)) (+ a b))) (print (let (x) x)) (print (let ((x 1)) (let ((x 2) (y x)) (list x y))))
