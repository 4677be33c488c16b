(let ((s (make-string-output-stream))) (dotimes (i 2000) (princ i s)) (print (length (get-output-stream-string s))))
