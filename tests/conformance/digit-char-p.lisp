(print (list (digit-char-p #\7) (digit-char-p #\a) (digit-char-p #\a 16) (digit-char-p #\Z 36) (digit-char-p #\8 8)))
(print (list (digit-char 7) (digit-char 11 16) (digit-char 10)))
(terpri)
