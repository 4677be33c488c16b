(print (loop for i from 10 downto 0 by 3 collect i))
(print (loop for i from 9 above 0 by 4 collect i))
(print (loop for i from 0 to 1 by 1/4 collect i))
