(format t "~(HeLLo World~)|~:(hello world~)|~@(hello WORLD~)|~:@(hello world~)~%")
(format t "~:(~a~)|~(~a~)~%" "foo-bar baz" 'SYM)
(format t "~@(~a~)~%" "123abc def")
