(print (handler-case (read-from-string "(") (error () 'caught)))
(print (handler-case (read-from-string ")") (error () 'caught)))
(print (ignore-errors (read-from-string "#<")))
