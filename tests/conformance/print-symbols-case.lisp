(print 'hello) (print '|Mixed Case|) (princ '|Mixed Case|) (terpri) (print :key) (princ :key) (terpri)
