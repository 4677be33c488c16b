(print (labels ((sq (x) (* x x))) (mapcar #'sq '(1 2 3))))
