(format t "~d~%~d~%" most-positive-fixnum most-negative-fixnum)
(format t "~:d~%~:d~%" most-positive-fixnum most-negative-fixnum)
(format t "~x ~b~%" most-positive-fixnum 0)
