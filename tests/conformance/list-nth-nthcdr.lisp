(print (nth 0 '(a b c))) (print (nth 2 '(a b c))) (print (nth 5 '(a b c))) (print (nthcdr 1 '(a b c))) (print (nthcdr 3 '(a b c)))
