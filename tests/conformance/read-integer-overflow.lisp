;; expected output written by hand: SBCL reads a bignum here, dessin signals a reader-error
(print (handler-case (read-from-string "4611686018427387904") (reader-error () 'too-large)))
(print (handler-case (read-from-string "-4611686018427387905") (reader-error () 'too-large)))
(print (read-from-string "-4611686018427387904"))
