(dotimes (i 12)
  (let ((x (* i 0.05)))
    (format t "~,1f ~,2f ~6,3f|~%" x x x)))
