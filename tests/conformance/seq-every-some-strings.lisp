(print (some #'digit-char-p "ab3d"))
(print (every #'alpha-char-p "abc"))
(print (notevery #'alpha-char-p "ab1"))
(print (some #'(lambda (c) (char= c #\z)) "abc"))
