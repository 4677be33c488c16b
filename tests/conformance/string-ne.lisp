(print (list (string/= "abc" "abd") (string/= "abc" "abc") (string/= "abc" "abcd") (string/= "x" "y")))
(terpri)
