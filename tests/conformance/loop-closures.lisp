(let ((fs (loop for i below 3 collect (lambda () i))))
  (print (mapcar #'funcall fs)))
(print (loop for i from 1 to 3 collect (let ((j i)) (* j j))))
