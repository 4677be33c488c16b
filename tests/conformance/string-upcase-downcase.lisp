(print (list (string-upcase "hello World 42") (string-downcase "HeLLo") (string-upcase 'abc)))
(print (list (string-downcase #\A) (string-upcase "") (string-downcase 'Mixed)))
(terpri)
