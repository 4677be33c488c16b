(let ((pl (list :a 1))) (setf (getf pl :b) 2) (setf (getf pl :a) 10) (print pl))
