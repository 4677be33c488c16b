(print #(1 2 3)) (print #()) (print #(a "b" #\c (d))) (princ #("s" #\c)) (terpri)
