(print (list (typep 1 t) (typep 1 nil) (typep :k 'keyword) (typep 'k 'keyword) (typep #\a 'character) (typep #'car 'function)))
