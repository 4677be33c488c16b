(let ((a (gensym)) (b (gensym))) (print (list (eq a b) (symbolp a) (string= (symbol-name a) (symbol-name a)))))
