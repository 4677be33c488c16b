(dolist (x '(1 2 3)) (when (= x 2) (go skip)) (princ x) skip) (terpri)
