(print '#'car)
(print (list 'function 'f))
(print '(#'a #'b))
(print ''#'c)
