;; LOOP: each clause keyword on a line of its own
(print '(loop for i below 10 collect i))
(print '(loop for i from 0 to 10 by 2 when (evenp i) collect i into evens and sum i into total finally (return (list evens total))))
(print '(loop (print 1) (print 2)))
(print '(loop))
(print '(loop repeat 3 do (print "hello")))
