(let ((lines nil))
  (dotimes (i 4)
    (push (format nil "~a:~d:~s:~5d|~{~a~^,~}" 'item i "q" (* i 7) (list i (+ i 1))) lines))
  (dolist (l (reverse lines)) (write-line l)))
