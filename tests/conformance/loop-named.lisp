(print (loop named outer for i from 1 to 3
             do (loop for j from 1 to 3
                      when (= (* i j) 4) do (return-from outer (list i j)))))
(print (loop named foo repeat 3 finally (return-from foo 'x)))
