;;; the pretty layout of structures inside lists, after format text, and nested past the margin
(defstruct pt x y)
(defstruct wrap (items nil) (label "a label that takes up quite a lot of room on the line"))
(print (make-wrap :items (list (make-pt :x 1 :y 2) (make-pt :x 3 :y 4) (make-pt :x 5 :y 6) (make-pt :x 7 :y 8) (make-pt :x 9 :y 10))))
(format t "~%value: ~s~%" (make-wrap :items (loop for i below 12 collect (make-pt :x i :y (* i i)))))
(print (list 1 2 (make-pt :x "string" :y #\c) 'sym))
(let ((*print-pretty* nil)) (print (make-wrap :items (list (make-pt) (make-pt)))))
(print (make-pt :x (make-pt :x (make-pt :x (make-pt :x 1 :y 2) :y 3) :y 4) :y "a long string to push past the margin of eighty"))
