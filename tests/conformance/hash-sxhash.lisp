(print (= (sxhash "abc") (sxhash (copy-seq "abc"))))
(print (= (sxhash '(1 2)) (sxhash (list 1 2))))
(print (integerp (sxhash 'foo)))
(print (>= (sxhash 42) 0))
