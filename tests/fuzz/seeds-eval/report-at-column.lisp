(defvar *e* (handler-case (error "bad ~a" (list 1 2 3 (loop for i below 30 collect i))) (error (c) c)))
(format nil "column ~a ~a" *e* (princ-to-string *e*))
(princ-to-string (make-condition 'simple-error :format-control "~a: ~s" :format-arguments (list "x" (loop for i below 50 collect 'abc))))
(format nil "~10a|~a" *e* (handler-case (error 'simple-error :format-control "~{~a~^, ~}" :format-arguments (list (list 1 2 3))) (error (c) (princ-to-string c))))
