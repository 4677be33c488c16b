;; every exponent marker reads a double (SBCL makes single-floats of f and s,
;; so only their values are compared here)
(print 1.5d0)
(print 3l2)
(print 1d-2)
(print 2e1)
(print (= 1.0f0 1))
(print (= 2.5s1 25))
(print (floatp 1.0f0))
