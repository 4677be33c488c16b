(print "line one
line two")
(princ "tab	here")
