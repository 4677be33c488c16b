(print (handler-case (warn "careful") (warning (c) (list 'warned (princ-to-string c)))))
