(princ "x") (print (fresh-line)) (print (fresh-line))
