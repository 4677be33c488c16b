; a comment line
(print 1) ; trailing comment
;; (print 2)
(print ;inside
 3)
(print '(a ; inside a list
 b))
