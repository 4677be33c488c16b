;;; type-of and typep across the kinds of value: 0 and 1 are BITs, other non-negative fixnums (INTEGER 0 most-positive-fixnum)
(dolist (x (list 0 5 -5 1/2 1.5 #\a "s" 'sym :kw nil t '(1) #(1 2) (make-hash-table) #'car (lambda (x) x) (make-string 2) (vector) 4611686018427387903 -4611686018427387904))
  (print (list (type-of x) (typep x 'atom) (typep x 'sequence) (typep x 'number) (typep x 'fixnum) (typep x '(integer 0 10)) (typep x '(or string symbol)) (typep x 'function))))
