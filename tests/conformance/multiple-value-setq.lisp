(let (a b) (multiple-value-setq (a b) (floor 9 4)) (print (list a b)))
