(defmacro try (form)
  `(print (handler-case ,form
            (undefined-function () 'undefined-function)
            (type-error () 'type-error)
            (error () 'error))))
(try (remove-if 'no-such-function-here '(1 2)))
(try (reduce 'no-such-function-here '(1 2)))
(try (sort (list 2 1) #'<  :key 'no-such-function-here))
(try (find-if #'car '(1 2)))
