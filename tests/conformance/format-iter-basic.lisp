(format t "~{~a~^, ~}~%" '(1 2 3))
(format t "~{~a~}~%" '(a b c))
(format t "[~{~a~^, ~}]~%" nil)
(format t "~{~a=~a~^ ~}~%" '(x 1 y 2))
