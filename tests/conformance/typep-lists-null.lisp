(print (list (typep nil 'null) (typep nil 'list) (typep nil 'symbol) (typep '(1) 'cons) (typep '(1) 'list) (typep 1 'atom)))
