;; pprint: a newline, then the object pretty printed whatever *print-pretty* is, no values
(pprint '(defun foo (x) (let ((y x)) (if y (print y) (list x y)))))
(pprint (loop for i below 40 collect i))
(let ((*print-pretty* nil)) (pprint '(let ((a 1)) a)))
(print (multiple-value-list (pprint 'a)))
(terpri)
(pprint "a string")
(pprint '(1 2) *standard-output*)
