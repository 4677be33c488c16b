(let ((x 1) (r '(2 3)))
  (print `(a . ,x))
  (print `(,x . ,r))
  (print `(a b . c)))
