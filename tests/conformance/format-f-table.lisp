(dotimes (i 5)
  (let ((x (* (+ i 1) 1.25)))
    (format t "~3d ~8,3f ~8,2f~%" i x (* x x))))
