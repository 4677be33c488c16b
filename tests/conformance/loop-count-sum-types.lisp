(print (loop for x in '(1 nil 2 nil) count x))
(print (loop for i from 1 to 4 sum (/ 1 i)))
(print (loop for i from 1 to 3 sum (* i 1.5)))
(print (loop for c across "hello" count (char= c #\l)))
