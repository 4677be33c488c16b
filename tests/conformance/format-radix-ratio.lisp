(format t "~x ~b ~o ~d~%" -37/5 5/3 9/8 7/2)
(format t "[~8x]~%" 255/16)
