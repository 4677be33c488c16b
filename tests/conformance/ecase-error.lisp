(print (handler-case (ecase 5 (1 'a) (2 'b)) (error () 'no-match)))
