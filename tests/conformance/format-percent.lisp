(format t "a~%b~3%c~%")
(format t "~0%d~%")
