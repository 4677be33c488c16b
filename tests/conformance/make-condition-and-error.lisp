(let ((c (make-condition 'simple-error :format-control "made ~a" :format-arguments '(1)))) (print (handler-case (error c) (simple-error (e) (list (eq e c) (princ-to-string e))))))
