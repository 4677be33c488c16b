(print (unwind-protect (progn (princ "body ") 'value) (princ "cleanup ")))
