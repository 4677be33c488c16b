#| block
   comment |#
(print 1)
#| outer #| nested |# still comment (print 2) |#
(print (+ 1 #| inline |# 2))
(print '(a #|x|# b))
