(print (loop for i from 1 to 3 collect i finally (print 'finished)))
(print (loop for x in '(1 2) finally (return (list 'end x))))
(print (let ((acc 0)) (loop for i from 1 to 10 do (incf acc i) finally (return acc))))
