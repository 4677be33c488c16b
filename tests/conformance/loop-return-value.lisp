(print (loop for x in '(1 2 3) do (when (= x 2) (return 'two))))
(print (loop repeat 3 do (+ 1 1)))
(print (multiple-value-list (loop for x in '(1 2) finally (return (values 'a 'b)))))
