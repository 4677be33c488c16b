(print 0) (print -12345) (print 4611686018427387903) (print 1/3) (print -2/4) (print 1.0) (print 0.1) (print 1.5e10) (print 1.0e-7) (print -0.0)
