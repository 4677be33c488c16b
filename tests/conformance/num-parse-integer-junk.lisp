(print (multiple-value-list (parse-integer "12abc" :junk-allowed t)))
(print (multiple-value-list (parse-integer "abc" :junk-allowed t)))
(print (multiple-value-list (parse-integer "  " :junk-allowed t)))
(print (multiple-value-list (parse-integer " 12 x" :junk-allowed t)))
