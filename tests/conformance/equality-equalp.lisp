(print (list (equalp "ab" "AB") (equalp 1 1.0) (equalp #\a #\A) (equalp '(1 "X") '(1.0 "x")) (equalp #(1 2) #(1 2))))
