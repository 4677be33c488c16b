(print (multiple-value-list (read-from-string "abc def")))
(print (multiple-value-list (read-from-string "(a b) c")))
(print (multiple-value-list (read-from-string "42")))
(print (multiple-value-list (read-from-string "  12  ")))
