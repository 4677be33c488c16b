;; atoms of every kind inside a broken list
(print (list 1.5 2/3 #\a #\Space "str" :key 'sym nil t 1.0e-7 123456789012345 -42 3.14159 "another string" #\Newline :another-keyword 'another-symbol 1/7))
(print (list '|Mixed Case| '|a b| (vector 1.0 2.0 3.0) 1000000.0 2000000.0 3000000.0 4000000.0 5000000.0))
(print (loop for i from 1 to 20 collect (/ 1.0 i)))
