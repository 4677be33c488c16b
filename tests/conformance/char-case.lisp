(print (list (char-upcase #\a) (char-upcase #\1) (char-downcase #\A) (char-downcase #\z)))
(terpri)
