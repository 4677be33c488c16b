(print (assoc 3 '((1 . a) (5 . b) (9 . c)) :test #'<))
(print (assoc 2 '((1 . a) (2 . b)) :key #'1+))
(print (assoc-if #'evenp '((1 . a) (2 . b) (4 . c))))
(print (assoc-if-not #'evenp '((2 . a) (3 . b))))
