;; dotted lists and pairs, short and long
(print '(a . b))
(print '(1 2 3 . 4))
(print (list* 100000 200000 300000 400000 500000 600000 700000 800000 900000 1000000 1100000 1200000 1300000))
(print (loop for i below 12 collect (cons i (* i 1000000))))
