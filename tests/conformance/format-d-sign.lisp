(format t "~@d ~@d ~@d~%" 5 -5 0)
(format t "~:@d~%" 1234567)
(format t "[~6@d]~%" 42)
