(print '(a b c))
(print '())
(print '(a (b (c)) d))
(print '( a   b
  c ))
(print (length '(1 2 3 4)))
