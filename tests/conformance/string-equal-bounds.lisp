(print (string-equal "xxHELLOxx" "hello" :start1 2 :end1 7))
(print (string-equal "abc" "ABD" :end1 2 :end2 2))
(print (string-lessp "abc" "ABD" :start1 1 :start2 1))
(terpri)
