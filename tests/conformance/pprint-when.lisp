;; WHEN, UNLESS, BLOCK, UNWIND-PROTECT, CATCH, RETURN-FROM
(print '(when a b c))
(print '(when (> x 0) (print "x is positive and this line is long") (setq y (+ y x)) (incf counter)))
(print '(unless (null list-of-things) (dolist (thing list-of-things) (process thing)) (finish-up)))
(print '(block outer (loop-forever) (return-from outer (values 1000000 2000000 3000000 4000000 5000000))))
(print '(unwind-protect (do-the-work with-these arguments and-more) (cleanup-everything 1 2 3) (done)))
(print '(catch 'tag (throw 'tag 1000000000000) (some-more-forms 100000000000 200000000000 300000)))
