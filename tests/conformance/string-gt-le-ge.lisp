(print (list (string> "abd" "abc") (string> "abc" "abd") (string> "abc" "ab")))
(print (list (string<= "abc" "abc") (string<= "abc" "abd") (string<= "abd" "abc")))
(print (list (string>= "abc" "ab") (string>= "abc" "abc") (string>= "ab" "abc")))
(terpri)
