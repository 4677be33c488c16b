(let ((s (make-string-output-stream))) (write 'sym :stream s) (print (get-output-stream-string s)))
