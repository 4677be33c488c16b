(print (loop for i of-type fixnum from 1 to 3 collect i))
(print (loop for i fixnum below 2 collect i))
(print (loop for x of-type double-float in '(1.0 2.0) sum x))
