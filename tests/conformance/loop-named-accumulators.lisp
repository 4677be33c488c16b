(print (loop for x in '(1 2 3 4)
             sum x into total
             count t into n
             maximize x into hi
             finally (return (list total n hi))))
(print (loop for x in '(5 1 4) minimize x into lo finally (return lo)))
(print (loop for w in '("a" "bb" "ccc") sum (length w) into s collect w into ws
             finally (return (cons s ws))))
