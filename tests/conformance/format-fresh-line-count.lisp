(format t "a~3&b~%")
(format t "~0&c~%")
