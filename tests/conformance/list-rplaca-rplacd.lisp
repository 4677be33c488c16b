(let ((c (list 1 2))) (rplaca c 'a) (rplacd c '(b)) (print c))
