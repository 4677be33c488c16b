;; expected output written by hand: SBCL has bignums, dessin signals integer overflow
(print (handler-case (expt 2 62) (arithmetic-error () 'overflow)))
(print (expt 2 61))
(print (handler-case (expt 10 19) (arithmetic-error () 'overflow)))
(print (expt 10 18))
(print (handler-case (expt 1/2 70) (arithmetic-error () 'overflow)))
(print (expt -2 61))
