;; HANDLER-CASE and IGNORE-ERRORS are laid out as calls
(print '(handler-case (/ 1 0) (division-by-zero (c) (print c) nil)))
(print '(handler-case (progn (do-something-risky 1 2 3) (do-something-else 4 5 6)) (error (condition) (format t "error: ~a~%" condition) nil)))
(print '(ignore-errors (do-something-risky 100000000 200000000) (do-something-else 300000000 400000000)))
