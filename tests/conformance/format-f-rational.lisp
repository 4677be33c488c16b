(format t "~f ~f ~f~%" 10 -5 1/4)
(format t "~,2f ~,2f ~,3f~%" 1/3 2/3 7)
