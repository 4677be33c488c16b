(print (list (typep 5 '(integer 0 10)) (typep 15 '(integer 0 10)) (typep 5 '(or string integer)) (typep 5 '(and integer (satisfies evenp))) (typep 'b '(member a b c)) (typep 1 '(not integer))))
