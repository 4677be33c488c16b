(dolist (x '(1 2 3)) (princ x) (princ " ")) (terpri) (print (dolist (x '(a b) 'done)))
