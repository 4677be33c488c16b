(print 'foo)
(print 'FooBar)
(print (eq 'abc 'ABC))
(print (symbol-name 'hello-world))
