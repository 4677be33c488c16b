(print (every #'identity '(1 2 nil)))
(print (some #'identity '(nil nil 3)))
(print (every #'numberp #(1 2.0 3/4)))
(print (notany #'consp '(a b (c))))
