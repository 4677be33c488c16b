(print (handler-case (read-from-string ")") (reader-error () 'reader-error)))
(print (handler-case (read-from-string "(a . b c)") (reader-error () 'reader-error)))
(print (handler-case (read-from-string "(. a)") (reader-error () 'reader-error)))
