(print (string-upcase "hello world" :start 2 :end 7))
(print (string-downcase "ABCDEF" :start 3))
(print (string-upcase "abc" :end nil))
(terpri)
