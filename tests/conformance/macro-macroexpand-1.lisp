(defmacro twice (x) `(progn ,x ,x)) (print (macroexpand-1 '(twice (f)))) (print (macroexpand-1 '(not-a-macro 1)))
