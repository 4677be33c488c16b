(format t "[~10a]~%" "abc")
(format t "[~3a]~%" "abcdef")
(format t "[~10a]~%" 'sym)
(format t "[~6a][~6a]~%" 42 -1.5)
