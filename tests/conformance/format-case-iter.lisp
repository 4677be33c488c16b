(format t "~:(~{~a~^ ~}~)~%" '("the" "quick" "BROWN" "fox"))
(format t "~@(~{~a~^ ~}~)~%" '(hello world))
(format t "~(~a ~s~)~%" 'ABC "DEF")
