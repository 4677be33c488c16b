(print (warn "a warning"))
