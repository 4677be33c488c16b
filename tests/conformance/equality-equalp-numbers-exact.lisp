(print (list (equalp 1/3 (/ 1.0 3)) (equalp 1/2 0.5) (equalp 2 2.0) (equalp '(1/4) '(0.25))))
(print (list (eql 0.0 -0.0) (eql 1.5 1.5) (eql 1/2 1/2) (eql 1/2 0.5) (equal 1/2 1/2)))
