(print '(#\a #\b))
(print '(#\( #\)))
(print (list #\Space #\Tab))
(print '#(#\x #\;))
