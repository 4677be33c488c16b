(let ((a 1) (b 2)) (setq a 10 b (+ a 1)) (print (list a b))) (print (let ((x 1)) (setq x (+ x 1))))
