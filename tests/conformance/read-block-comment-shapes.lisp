#||#
(print 1)
#|a|b|#
(print 2)
#|| ||#
(print 3)
#|#|#||#|#|#
(print 4)
