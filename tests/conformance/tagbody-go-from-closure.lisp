(let ((out nil)) (tagbody (mapc (lambda (x) (if (= x 2) (go done) (push x out))) '(1 2 3)) done) (print out))
