(print (block b (return-from b 1) 2)) (print (block nil (return 3) 4)) (print (block b 5))
