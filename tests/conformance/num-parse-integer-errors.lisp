(print (handler-case (parse-integer "12abc") (parse-error () 'parse-error)))
(print (handler-case (parse-integer "") (error () 'error)))
(print (handler-case (parse-integer "1 2") (error () 'error)))
(print (handler-case (parse-integer 12) (type-error () 'type-error)))
