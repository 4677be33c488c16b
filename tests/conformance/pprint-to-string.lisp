;; print-to-string functions and format nil start at column 0
(print (prin1-to-string (loop for i below 40 collect i)))
(print (princ-to-string (loop for i below 40 collect (format nil "s~d" (* i 1001)))))
(print (format nil "~s" (loop for i below 40 collect i)))
(print (format nil "xxxxxxxxxxxxxxxxxxxxxxxxxxxxxx ~a" (loop for i below 40 collect i)))
(print (format nil "~50a|" (loop for i below 40 collect i)))
(print (write-to-string (loop for i below 40 collect i)))
