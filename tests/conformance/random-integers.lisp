;;; random on integers: SBCL's Mersenne Twister from the standard seed, masked chunks,
;;; rejection of values past the limit; limits of one and two chunks
(print (loop repeat 30 collect (random 10)))
(print (loop repeat 10 collect (random 1)))
(print (loop repeat 10 collect (random 2)))
(print (loop repeat 8 collect (random 256)))
(print (loop repeat 8 collect (random 257)))
(print (loop repeat 4 collect (random 4294967295)))
(print (loop repeat 4 collect (random 4294967296)))
(print (loop repeat 4 collect (random 4294967297)))
(print (loop repeat 4 collect (random 1000000000000000)))
(print (random 4611686018427387903))
;; past the first 624 words the state is regenerated
(print (let ((sum 0)) (dotimes (i 3000 sum) (incf sum (random 1000)))))
(print (random 1000))
