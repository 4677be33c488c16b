;; "2." is the integer 2 in CL, not a float
(print 2.)
(print -17.)
(print (integerp 10.))
