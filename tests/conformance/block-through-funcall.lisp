(print (block b (mapc (lambda (x) (when (> x 2) (return-from b x))) '(1 2 3 4)) 'none))
