(print (loop for i from 1 to 3 collect (loop for j from 1 to i collect j)))
(print (loop for i below 3 append (loop for j below 2 collect (list i j))))
(print (loop for i from 1 to 3 sum (loop for j from 1 to i sum j)))
