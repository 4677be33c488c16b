(print (member 2 '((1 . a) (2 . b) (3 . c)) :key #'car))
(print (member 'b '((1 . a) (2 . b)) :key #'cdr))
(print (member 3 '(1 2 3 4) :test #'<))
(print (member 3 '(1 2 3 4) :test-not #'>))
