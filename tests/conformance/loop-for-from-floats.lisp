(print (loop for x from 0.0 to 1.0 by 0.25 collect x))
(print (loop for x from 1/2 to 2 by 1/2 collect x))
(print (loop for i from 3 to 1 collect i))
