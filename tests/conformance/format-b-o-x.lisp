(format t "~b ~o ~x ~x~%" 5 8 255 -255)
(format t "~:x ~8,'0b ~@o~%" 123456789 5 64)
