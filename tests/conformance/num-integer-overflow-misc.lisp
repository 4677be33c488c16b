;; expected output written by hand: SBCL has bignums, dessin signals integer overflow
(print (handler-case (truncate 1e30) (arithmetic-error () 'overflow)))
(print (handler-case (floor -4611686018427387904 -1) (arithmetic-error () 'overflow)))
(print (handler-case (lcm 4611686018427387903 2) (arithmetic-error () 'overflow)))
(print (handler-case (parse-integer "99999999999999999999") (arithmetic-error () 'overflow)))
