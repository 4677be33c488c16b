(print (nth-value 1 (floor 7 2))) (print (nth-value 0 (values 'a 'b))) (print (nth-value 5 (values 1)))
