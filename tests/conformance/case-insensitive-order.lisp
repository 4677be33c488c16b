;;; the case-insensitive comparisons fold to lower case, so the characters between Z and a
;;; ([ \ ] ^ _ `) sort before every letter
(print (list (char-lessp #\_ #\a) (char-lessp #\_ #\A) (char-greaterp #\_ #\a) (char-lessp #\[ #\a)))
(print (list (char-not-lessp #\_ #\A) (char-not-greaterp #\_ #\A) (char-not-lessp #\b #\B #\a)
             (char-not-greaterp #\a #\B #\b #\c)))
(print (list (string-lessp "_" "a") (string-lessp "abc_" "ABCa") (string-greaterp "[" "a")
             (string-not-greaterp "_" "A") (string-not-lessp "Zebra" "apple")))
(print (sort (copy-seq "a-b_c d[Z]") #'char-lessp))
(print (sort (list "b" "_x" "A" "^" "a" "Z" "z") #'string-lessp))
