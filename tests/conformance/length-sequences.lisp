(print (list (length "abc") (length #(1 2)) (length '(1 2 3)) (length "") (length nil) (length (vector))))
(terpri)
