(print (list (string< "abc" "abd") (string< "abc" "abc") (string< "ab" "abc") (string< "abc" "ab")))
(print (list (string< "" "a") (string< "a" "") (string< "apple" "banana") (string< "Zebra" "apple")))
(terpri)
