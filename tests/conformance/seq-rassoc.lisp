(print (rassoc 2 '((a . 1) (b . 2) (c . 2))))
(print (rassoc "x" '((a . "y") (b . "x")) :test #'string=))
(print (rassoc-if #'zerop '((a . 1) (b . 0))))
(print (rassoc 9 '((a . 1))))
