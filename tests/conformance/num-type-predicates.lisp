(print (list (numberp 1) (numberp 1.0) (numberp 1/2) (numberp 'a) (numberp "1")))
(print (list (integerp 1) (integerp 1.0) (integerp 1/2)))
(print (list (rationalp 1) (rationalp 1/2) (rationalp 0.5)))
(print (list (floatp 1.0) (floatp 1) (realp 1) (realp 1.5) (realp #\a)))
