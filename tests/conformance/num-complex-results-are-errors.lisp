;; expected output written by hand: SBCL returns complex numbers, which dessin does not have
(print (handler-case (sqrt -4.0) (arithmetic-error () 'no-complex)))
(print (handler-case (log -1.0) (arithmetic-error () 'no-complex)))
(print (handler-case (asin 2.0) (arithmetic-error () 'no-complex)))
(print (handler-case (expt -8.0 1/3) (arithmetic-error () 'no-complex)))
