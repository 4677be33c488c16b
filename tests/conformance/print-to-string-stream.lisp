(let ((s (make-string-output-stream))) (princ "hello " s) (prin1 "w" s) (print 1 s) (print (get-output-stream-string s)) (print (get-output-stream-string s)))
