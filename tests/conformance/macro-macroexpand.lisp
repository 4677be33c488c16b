(defmacro m1 (x) `(m2 ,x)) (defmacro m2 (x) `(list ,x)) (print (macroexpand '(m1 7))) (print (m1 7))
