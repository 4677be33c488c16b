(print (list (string #\a) (string 'foo) (string "bar") (string :key)))
(terpri)
