(catch 'x (unwind-protect (unwind-protect (throw 'x 1) (princ "inner ")) (princ "outer "))) (terpri)
