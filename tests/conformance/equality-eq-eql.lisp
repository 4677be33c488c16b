(print (list (eq 'a 'a) (eq 1 1) (eql 1 1) (eql 1.0 1.0) (eql 1 1.0) (eql #\a #\a) (eql "a" "a") (eq nil '())))
