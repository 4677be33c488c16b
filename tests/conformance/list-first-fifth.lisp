(let ((l '(1 2 3 4 5 6))) (print (list (first l) (second l) (third l) (fourth l) (fifth l) (rest l))))
