(format t "~@[x=~a~]|~@[y=~a~]|~%" 5 nil)
(format t "~@[~a ~]~a~%" nil 'end)
