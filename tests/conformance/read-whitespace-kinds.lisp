(print '(a	b
cd))
(print (read-from-string "  	
 x"))
