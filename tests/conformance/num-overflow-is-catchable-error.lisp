;; expected output written by hand: SBCL has bignums, dessin signals integer overflow
(print (handler-case (* 4611686018427387903 4611686018427387903) (error () 'error)))
(print (ignore-errors (+ 4611686018427387903 4611686018427387903)))
