(print (parse-integer "zz" :radix 36))
(print (parse-integer "Zz" :radix 36))
(print (parse-integer "777" :radix 8))
(print (multiple-value-list (parse-integer "129" :radix 8 :junk-allowed t)))
