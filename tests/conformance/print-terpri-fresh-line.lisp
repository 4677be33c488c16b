(princ "a") (fresh-line) (fresh-line) (princ "b") (terpri) (fresh-line) (princ "c") (terpri) (print (fresh-line))
