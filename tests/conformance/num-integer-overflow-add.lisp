;; expected output written by hand: SBCL has bignums, dessin signals integer overflow
(print (handler-case (+ 4611686018427387903 1) (arithmetic-error () 'overflow)))
(print (handler-case (- -4611686018427387904 1) (arithmetic-error () 'overflow)))
(print (handler-case (1+ 4611686018427387903) (arithmetic-error () 'overflow)))
(print (+ 4611686018427387902 1))
