;;; format parameters of the wrong kind are errors: a character where a count or width is
;;; needed, an integer where a padding character is needed; ~^ compares either kind
(dolist (c '("~'xd" "~5,65d" "~8,2,1,'*e" "~'*f" "~5,,,65a" "~5,'xa" "~'a%" "~5,3,'xf" "~3%" "~5,'xd"))
  (print (list c (handler-case (format nil c 12) (error () :error)))))
(print (handler-case (format nil "~v,2f" #\a 1.5) (error () :error)))
(print (handler-case (format nil "~vd" #\a 15) (error () :error)))
(print (handler-case (format nil "~5,vd" 65 15) (error () :error)))
(print (handler-case (format nil "~5,vd" #\* 15) (error () :error)))
(print (format nil "~{~a~'a,'a^,~}" '(1 2 3)))
(print (format nil "~{~a~'a,'b^,~}" '(1 2 3)))
(print (format nil "~{~a~1,1^,~}" '(1 2 3)))
(print (format nil "~1[a~;b~]"))
(print (handler-case (format nil "~'a[a~;b~]") (error () :error)))
(print (handler-case (format nil "~'a*" 1 2) (error () :error)))
