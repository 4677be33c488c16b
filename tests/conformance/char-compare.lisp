(print (list (char= #\a #\a #\a) (char= #\a #\b) (char< #\a #\b #\c) (char< #\a #\c #\b)))
(print (list (char> #\c #\b) (char<= #\a #\a #\b) (char>= #\a #\b) (char/= #\a #\b #\a) (char/= #\a #\b #\c)))
(print (list (char-equal #\a #\A) (char-lessp #\a #\B) (char= #\a)))
(terpri)
