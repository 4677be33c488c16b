(defmacro try (form)
  `(print (handler-case ,form
            (type-error () 'type-error)
            (error () 'error))))
(try (subseq "abc" 4))
(try (subseq '(1 2 3) 1 5))
(try (subseq #(1 2) -1))
(try (subseq 'abc 0))
(try (subseq "abc" 1 1))
