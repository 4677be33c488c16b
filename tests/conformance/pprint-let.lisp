;; LET and LET*: bindings, then the body after a mandatory newline
(print '(let ((a 1)) a))
(print '(let ((a 1) (b 2)) (+ a b) (* a b)))
(print '(let* ((a 1) (b (+ a 1))) b))
(print '(let () 1))
(print '(let (a b c) (list a b c)))
(print '(let ((alpha-value (compute-something-long 1 2 3)) (beta-value (compute-something-else 4 5 6)) (gamma 7)) (list alpha-value beta-value gamma)))
(print '(let ((x (list 100000000 200000000 300000000 400000000 500000000 600000000 700000000))) x))
(print '(1 (let ((a 1)) a) 2))
