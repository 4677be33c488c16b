(format t "~f ~f~%" 1e-7 1.5e-5)
(format t "~,3f ~,3f ~,10f~%" 1e-7 0.0004 1e-7)
(format t "~,15f ~,20f~%" 0.1 0.1)
