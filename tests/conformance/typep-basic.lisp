(print (list (typep 1 'integer) (typep 1 'fixnum) (typep 1.0 'float) (typep 1/2 'ratio) (typep 1/2 'rational) (typep 1 'number) (typep "a" 'string) (typep 'a 'symbol)))
