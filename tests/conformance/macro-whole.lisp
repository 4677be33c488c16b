(defmacro w (&whole form x) `(list ',form ,x)) (print (w 5))
