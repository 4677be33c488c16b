(print (let* ((a 1) (b (+ a 1)) (c (* b 2))) (list a b c)))
