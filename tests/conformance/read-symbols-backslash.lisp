(print 'foo\bar)
(print (symbol-name 'a\ b))
(print 'a\(b)
(print (symbol-name '\1))
