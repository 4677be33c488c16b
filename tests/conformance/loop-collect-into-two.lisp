(print (loop for x in '(1 2 3 4 5 6)
             when (evenp x) collect x into evens
             else collect x into odds
             finally (return (list evens odds))))
(multiple-value-bind (a b)
    (loop for i from 1 to 5
          collect i into xs
          collect (* i i) into ys
          finally (return (values xs ys)))
  (print a) (print b))
