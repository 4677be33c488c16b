(print (list (string= "abc" "abc") (string= "abc" "abd") (string= "abc" "ABC") (string= "" "")))
(print (list (string= "abc" "xabcx" :start2 1 :end2 4) (string= "abcd" "abc" :end1 3)))
(print (list (string= 'abc "ABC") (string= #\a "a") (string= "ab" "abc")))
(terpri)
