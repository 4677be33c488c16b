;; LOOP's BY must be a positive number: a step of zero or below is a type-error (it would
;; otherwise loop for ever), whether the step is a constant or computed.
(print (handler-case (loop for x from 1 to 10 by 0 collect x) (type-error () :type-error)))
(print (handler-case (loop for x from 10 downto 1 by -2 collect x) (type-error () :type-error)))
(print (let ((s 0)) (handler-case (loop for x from 1 to 10 by s collect x) (type-error () :type-error))))
(print (let ((s 3)) (loop for x from 1 to 10 by s collect x)))
(print (loop for x from 0 to 1 by 1/4 collect x))
(print (loop for x from 10 downto 1 by 2.5 collect x))
