;;; LOOP refuses a variable bound twice (by for, with, a destructuring pattern or into),
;;; while one INTO variable may take several accumulations of the same kind
(defmacro try (form)
  `(handler-case (eval ',form) (program-error () :program-error)))
(print (try (loop for y from 0 for y in '(1 2) collect y)))
(print (try (loop with x = 1 for x below 3 collect x)))
(print (try (loop for (a a) in '((1 2)) collect a)))
(print (try (loop for x in '(1 2) collect x into x)))
(print (try (loop for x in '(1 2) and x = 3 collect x)))
(print (try (loop with a = 1 with a = 2 return a)))
(print (try (loop for x in '(1 2 3) collect x into r collect (* x 10) into r finally (return r))))
(print (try (loop for x in '(1 2 3) for y = (* x x) collect (list x y))))
(print (try (loop for (a . b) in '((1 . 2) (3 . 4)) collect (+ a b))))
