;; DO, DO*, DOLIST, DOTIMES
(print '(dolist (x list) (print x)))
(print '(dolist (element list-of-elements result) (print element) (setq total (+ total element)) (incf count)))
(print '(dotimes (i 10) (print i) (print (* i i)) (print (* i i i)) (print (* i i i i)) (print i)))
(print '(do ((i 0 (1+ i)) (acc nil (cons i acc))) ((>= i 10) (nreverse acc)) (print i)))
(print '(do ((i 0 (1+ i))) ((= i 3)) (print i)))
(print '(do* ((i 0 (1+ i)) (j i (+ j i))) ((> j 100000000000) (list i j)) (print (list i j)) (tag) (go tag)))
(print '(tagbody start (print 1) (when (> x 10) (go end)) (incf x) (go start) end (print "this is the end")))
