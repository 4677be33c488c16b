(let ((h (make-hash-table :test 'equal)))
  (dotimes (i 3) (setf (gethash "same" h) i))
  (print (hash-table-count h))
  (print (gethash "same" h)))
