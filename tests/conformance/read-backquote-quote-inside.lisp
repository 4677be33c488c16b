(let ((x 5))
  (print `(a 'b ,x))
  (print `'(,x))
  (print `(quote ,x)))
