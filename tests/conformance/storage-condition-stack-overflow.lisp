(defun deep (n) (+ 1 (deep (+ n 1)))) (print (handler-case (deep 0) (storage-condition () 'overflow))) (print 'still-alive)
