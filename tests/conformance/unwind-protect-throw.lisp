(print (catch 'x (unwind-protect (throw 'x 'thrown) (princ "cleaned "))))
