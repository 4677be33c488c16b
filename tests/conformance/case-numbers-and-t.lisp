(print (case 3 (1 'one) (3 'three) (t 'many))) (print (case 9 (1 'one) (t 'many))) (print (case 'x (y 1)))
