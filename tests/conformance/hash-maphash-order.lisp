(let ((h (make-hash-table)))
  (dolist (k '(c a d b e)) (setf (gethash k h) (string k)))
  (maphash (lambda (k v) (print (list k v))) h))
