(print (handler-case (read-from-string "foo:") (end-of-file () 'eof)))
(print (handler-case (read-from-string ":") (end-of-file () 'eof)))
(print (handler-case (read-from-string "a:b:c") (reader-error () 'reader-error)))
