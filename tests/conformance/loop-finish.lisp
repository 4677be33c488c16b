(print (loop for i from 1 to 10 collect i when (= i 3) do (loop-finish)))
(print (loop for x in '(1 2 3 4) sum x into s when (> s 3) do (loop-finish) finally (return s)))
