(print '(1 (2 (3 (4)))) ) (print '(() (()) ((())))) (print (list nil nil))
