(print (loop for x in '(1 2 3 4 5) collect x while (< x 3)))
(print (loop for x in '(1 2 3 4 5) collect x until (= x 2)))
(print (loop for i from 1 sum i into s while (< s 10) finally (return (list i s))))
