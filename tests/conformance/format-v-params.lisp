(format t "~v,'0d ~va|~%" 6 42 5 "ab")
(format t "~#a|~%" "x" 1 2)
(format t "~vd|~%" nil 7)
(format t "~v,vf~%" 8 2 3.14159)
