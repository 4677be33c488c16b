(prin1 "a \"q\" b") (terpri) (princ "a \"q\" b") (terpri) (print "x") (terpri)
