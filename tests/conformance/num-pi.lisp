(print pi)
(print (* 2 pi))
(print (/ pi 4))
(print (floatp pi))
