;;; random's bad arguments are type errors
(dolist (x (list 0 -5 -1.0 0.0 1/2 'a "10" nil))
  (print (handler-case (progn (random x) :no-error)
           (type-error () :type-error))))
(print (handler-case (random 10 5) (type-error () :type-error)))
(print (handler-case (make-random-state 42) (type-error () :type-error)))
(print (handler-case (make-random-state "s") (type-error () :type-error)))
