;;; random on floats: 52 random significand bits under 1.0's exponent, minus 1.0, times
;;; the limit
(print (loop repeat 6 collect (random 1.0)))
(print (random 100.0))
(print (random 0.001))
(print (random 1d10))
(print (loop repeat 5 collect (floor (random 10.0))))
(print (let ((lo 1.0) (hi 0.0))
         (dotimes (i 2000) (let ((r (random 1.0))) (setf lo (min lo r) hi (max hi r))))
         (list (< 0 lo 0.01) (< 0.99 hi 1.0))))
(print (list (random 5) (random 5.0) (random 5)))
