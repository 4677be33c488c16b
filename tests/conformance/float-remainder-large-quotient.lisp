;;; mod and rem of floats find the remainder even where the quotient would not be a
;;; fixnum, computed as SBCL does: r = x - (truncate (/ x y)) * y
(print (rem -987777777801 1.5e-7))
(print (mod 1e300 7.0))
(print (rem 1e300 3.0))
(print (mod -1e20 3.0))
(print (rem 123456789.123 1e-12))
(print (list (rem -0.0 5) (mod -0.0 5) (rem 7.5 2) (mod -7.5 2) (rem 7.5 -2) (mod 7.5 -2)))
(print (multiple-value-list (floor 7.5 2)))
(print (multiple-value-list (round 2.5)))
(print (multiple-value-list (round -3.5 1)))
(print (multiple-value-list (ceiling -0.25)))
