(let ((x 1) (l '(2 3))) (print `(a ,x ,@l b)) (print `(x . ,x)) (print `(nested (,x) ,@l ,@nil)))
