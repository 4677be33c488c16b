;; MAPCAN and MAPCON join their results as SBCL's functions do: NIL is passed over, any other
;; result stands as the cdr of the last cons so far (an atom result, until the next one).
(print (mapcan #'evenp '(1 2 3 4)))
(print (mapcan #'evenp '(1 2 3 4 5)))
(print (mapcan #'identity (list (list 1) 2)))
(print (mapcan #'identity (list (list 1) 2 nil)))
(print (mapcan #'identity (list (list 1) 2 (list 3))))
(print (mapcan #'identity (list 2 nil (list 3 4) 5 (list 6))))
(print (mapcan (lambda (x y) (if (< x y) (list x y) x)) '(1 5 2 7) '(2 3 4 1)))
(print (mapcon #'car (list (list 1) 2 (list 3))))
(print (mapcon (lambda (tail) (car tail)) '(1 2)))
(print (mapcon (lambda (tail) (if (cdr tail) (list (car tail)) :end)) '(a b c)))
(print (mapcon #'copy-list '(1 2 3)))
(print (let ((n 0)) (list (mapcan (lambda (x) (incf n) (and (oddp x) (list x))) '(1 2 3 5)) n)))
