(print (list (char-code #\A) (char-code #\a) (char-code #\Space) (char-code #\Newline) (char-code #\0)))
(print (list (code-char 97) (code-char 65) (code-char 32) (code-char 10)))
(print (code-char (+ (char-code #\a) 1)))
(terpri)
