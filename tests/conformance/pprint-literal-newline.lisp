;; newlines inside strings, symbols and characters are kept and end the line: fills after them break
(terpri)
(princ (list #\a #\Newline #\b 100000000 200000000 300000000 400000000 500000000 600000000 700000000))
(print (list '|a
b| 'c))
(print (list "abc" (list "x
y
z" 1 2) 3))
(terpri)
(princ (list "x
y" "z"))
(print (list (vector "p
q") 1))
