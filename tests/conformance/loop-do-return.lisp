(loop for i from 1 to 3 do (print i))
(print (loop for i from 1 when (> (* i i) 20) return i))
(print (loop for x in '(a b c) do (print x) finally (return 'done)))
(print (loop for i below 5 do (when (= i 3) (return (* i 100)))))
