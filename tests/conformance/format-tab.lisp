(format t "ab~10tc~5,3td~%")
(format t "~a~8t~a~%" "name" "value")
(format t "x~3@ty~%")
(format t "abc~2,4@t|~%")
