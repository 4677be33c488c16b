(print (sort (list "pear" "Apple" "fig" "apple" "Fig") #'string<))
(print (sort (list "pear" "Apple" "fig" "banana") #'string-lessp))
(print (remove-if-not (lambda (s) (string= s "fig" :end1 (min 3 (length s)))) (list "fig" "fight" "fog" "fi")))
(terpri)
