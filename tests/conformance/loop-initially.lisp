(print (loop initially (print 'start) for i from 1 to 2 collect i))
(print (loop for x in '(1 2) initially (print 'go) collect x finally (print 'stop)))
