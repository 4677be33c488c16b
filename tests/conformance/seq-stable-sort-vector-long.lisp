(let ((v (make-array 40)))
  (dotimes (i 40) (setf (aref v i) (cons (mod i 3) i)))
  (stable-sort v #'< :key #'car)
  (print (map 'list #'cdr (subseq v 0 14))))
