(print (do ((i 0 (1+ i))) ((> i 100) 'never) (when (= i 7) (return 'seven))))
