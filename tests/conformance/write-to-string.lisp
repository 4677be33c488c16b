(print (write-to-string '(1 "x" #\y)))
(print (write-to-string '(1 "x" #\y) :escape nil))
(print (write-to-string 42))
(terpri)
