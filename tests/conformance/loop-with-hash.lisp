(let ((h (make-hash-table)))
  (loop for k in '(a b c) for v from 1 do (setf (gethash k h) v))
  (print (loop for k in '(a b c d) collect (gethash k h 0))))
