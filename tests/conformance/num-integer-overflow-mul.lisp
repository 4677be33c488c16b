;; expected output written by hand: SBCL has bignums, dessin signals integer overflow
(print (handler-case (* 4611686018427387903 2) (arithmetic-error () 'overflow)))
(print (handler-case (* 3037000500 3037000500) (arithmetic-error () 'overflow)))
(print (* 2147483648 2147483647))
(print (handler-case (abs -4611686018427387904) (arithmetic-error () 'overflow)))
