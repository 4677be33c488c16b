(print (map 'list #'char-code "Hello"))
(print (map 'string #'code-char '(72 105 33)))
(print (map 'string (lambda (c) (code-char (+ 1 (char-code c)))) "HAL"))
(terpri)
