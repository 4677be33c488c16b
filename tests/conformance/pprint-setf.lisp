;; SETQ and SETF: pairs on lines of their own
(print '(setq a 1))
(print '(setq a 1 b 2))
(print '(setf (car x) 1 (cdr x) 2 (gethash key table) value))
(print '(setf some-variable (compute-a-value-with-a-long-name 100000000 200000000 300000000 400000)))
(print '(setq a))
(print '(incf x 10))
(print '(push (list 100000000 200000000 300000000 400000000) list-of-things-with-a-long-name))
