(defmacro try (form)
  `(print (handler-case ,form
            (type-error () 'type-error)
            (error () 'error))))
(try (fill 5 0))
(try (fill (list 1 2) 0 :end 5))
(try (replace (list 1 2) 7))
(try (fill (copy-seq "ab") 5))
