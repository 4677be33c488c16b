(format t "[~@{~a~^, ~}]~%")
(format t "[~@{~a~^, ~}]~%" 1)
(format t "[~:@{~a~}]~%")
