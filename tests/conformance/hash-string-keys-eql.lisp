(let ((h (make-hash-table)))
  (setf (gethash "abc" h) 1)
  (print (gethash (copy-seq "abc") h))
  (print (hash-table-count h)))
