(print (length '(1 2 3))) (print (length nil)) (print (length "abcd"))
