(print (loop for x in '(1 2 3) sum x into s finally (return (* s 10))))
(print (loop for x in '(1 2 3) count (oddp x) into n finally (return n)))
(print (loop for i from 1 to 5 collect i into l finally (return (reverse l))))
