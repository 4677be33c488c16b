(print (labels ((walk (tree) (if (consp tree) (+ (walk (car tree)) (walk (cdr tree))) (if (numberp tree) tree 0)))) (walk '(1 (2 3) (4 (5))))))
