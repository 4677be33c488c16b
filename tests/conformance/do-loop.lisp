(print (do ((i 0 (+ i 1)) (acc '() (cons i acc))) ((= i 5) acc)))
