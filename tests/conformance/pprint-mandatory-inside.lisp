;; a form that must break (IF, LET with a body) breaks the lists around it too
(print '(1 (if a b c) 2))
(print '(list (let ((a 1)) a) 3))
(print '((loop for i below 3 collect i) (loop for j below 3 collect j)))
(print (list 1 2 "a
b" 3 4))
(print (vector 1 '(if a b) 2))
