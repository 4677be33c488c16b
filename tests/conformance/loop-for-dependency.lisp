(print (loop for x from 1 to 3 for y = (* x x) for z = (+ y 1) collect (list x y z)))
(print (loop with base = 10 for i below 3 collect (+ base i)))
(print (loop for i from 1 to 3 for acc = i then (* acc i) collect acc))
