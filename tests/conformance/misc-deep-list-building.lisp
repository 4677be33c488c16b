(defun build (n) (let ((l nil)) (dotimes (i n l) (push i l)))) (print (length (build 5000))) (print (car (build 5000)))
