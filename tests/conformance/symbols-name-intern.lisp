(print (symbol-name 'abc)) (print (eq (intern "ABC") 'abc)) (print (symbol-name :key)) (print (eq 'Foo 'FOO))
