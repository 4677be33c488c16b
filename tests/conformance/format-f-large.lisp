(format t "~f~%" 1e10)
(format t "~f~%" 1e22)
(format t "~,2f~%" 12345678901.0)
(format t "~f~%" 1.5e15)
