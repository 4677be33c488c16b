(print (multiple-value-list (read-from-string "abc def" t nil :start 4)))
(print (multiple-value-list (read-from-string "12345" t nil :end 2)))
(print (multiple-value-list (read-from-string "a b" t nil :preserve-whitespace t)))
