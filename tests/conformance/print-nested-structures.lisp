(print '(#(1 (2 #(3))) (a . #(b))))
(print (list (cons 1 2) #(x) "s"))
