(print (list (write-to-string 1.5) (write-to-string 1/3) (write-to-string -7) (write-to-string 1e10)))
(print (write-to-string "q" :escape t))
(terpri)
