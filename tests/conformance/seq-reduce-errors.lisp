(defmacro try (form)
  `(print (handler-case ,form
            (type-error () 'type-error)
            (program-error () 'program-error)
            (error () 'error))))
(try (reduce #'+ '(1 a 2)))
(try (reduce #'+ '(1 2) :initial-value))
(try (every 5 '(1)))
(try (some #'evenp 5))
