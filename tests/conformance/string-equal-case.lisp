(print (list (string-equal "aBc" "ABC") (string-equal "abc" "abd") (string-equal 'foo "FoO")))
(print (list (string-lessp "aBc" "ABd") (string-greaterp "B" "a") (string-not-equal "ab" "AB")))
(print (list (string-not-greaterp "abc" "ABC") (string-not-lessp "b" "A")))
(terpri)
