(print 42) (print -7) (print "str") (print #\a) (print :key) (print nil) (print t) (print 1.5)
