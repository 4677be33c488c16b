(print (handler-case (read-from-string "(a b") (end-of-file () 'eof)))
(print (handler-case (read-from-string "\"abc") (end-of-file () 'eof)))
(print (handler-case (read-from-string "#|x") (end-of-file () 'eof)))
(print (handler-case (read-from-string "'") (end-of-file () 'eof)))
