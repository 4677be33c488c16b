(print (loop for x across #(1 2 3) collect (* 2 x)))
(print (loop for c across "abc" collect (char-upcase c)))
(print (loop for x across #() collect x))
(print (loop for x across (vector 5 6 7) for i from 0 collect (list i x)))
