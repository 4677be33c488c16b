(print '("a" ("b" ("c")) . "d")) (princ '("a" ("b"))) (terpri)
