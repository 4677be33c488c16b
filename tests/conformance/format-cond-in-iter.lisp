(format t "~{~:[-~;~a~]~^ ~}~%" '(t 1 nil t 2))
(format t "~{~a~:[~;!~]~^,~}~%" '(x nil y t))
