(print (multiple-value-list (parse-integer "abc123def" :start 3 :end 6)))
(print (multiple-value-list (parse-integer "12345" :end 2)))
(print (multiple-value-list (parse-integer "x99" :start 1)))
