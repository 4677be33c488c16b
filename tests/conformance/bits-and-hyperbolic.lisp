;;; logand logior logxor lognot ash integer-length logcount logbitp on fixnums (two's complement), and the hyperbolic functions of doubles
(print (list (logand) (logand 12 10) (logand -1 5) (logand -8 -3) (logior) (logior 12 10 1) (logxor 12 10) (logxor -1 5) (lognot 5) (lognot -1)))
(print (list (ash 1 10) (ash -1 10) (ash 1024 -3) (ash -1024 -3) (ash -5 -1) (ash 5 -10) (ash -5 -100) (ash 0 100) (ash 1 61)))
(print (list (integer-length 0) (integer-length 1) (integer-length 255) (integer-length 256) (integer-length -1) (integer-length -256) (integer-length -257) (integer-length 4611686018427387903)))
(print (list (logcount 0) (logcount 7) (logcount -1) (logcount -8) (logcount 255)))
(print (list (logbitp 0 5) (logbitp 1 5) (logbitp 2 5) (logbitp 100 -1) (logbitp 100 1)))
(print (list (sinh 1.0) (cosh 1.0) (tanh 0.5) (asinh 2.0) (acosh 2.0) (atanh 0.5)))
(print (handler-case (atanh 1.0) (division-by-zero () :division-by-zero) (error () :error)))
(print (handler-case (logand 1.5 1) (type-error () :type-error)))
