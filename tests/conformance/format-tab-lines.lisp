(format t "~a~10t|~%~a~10t|~%" "short" "a bit longer")
(format t "~{~a~6t~a~%~}" '(1 one 22 two))
