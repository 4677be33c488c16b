(print (string-capitalize "hello WORLD foo-bar 3abc"))
(print (string-capitalize "x"))
(terpri)
