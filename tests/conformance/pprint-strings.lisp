;; strings and symbols longer than a line never break; a newline inside a string
(print (list "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa" "bbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbb" "c"))
(print (list (make-string 100 :initial-element #\x) 1 2))
(print '(a "x
y" b))
(print '(aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa b c))
(print (list "line one
line two" 100000000 200000000 300000000 400000000 500000000 600000000 700000000 800000000))
