(format t "~a ~a ~a ~a~%" 1 "str" 'sym #\c)
(format t "~a|~a|~a~%" nil '(1 "two" #\3) 2.5)
