(defmacro doc-m (x) "A documented macro." x) (print (doc-m 3)) (print (documentation 'doc-m 'function))
