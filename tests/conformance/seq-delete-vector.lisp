(let ((v (vector 1 2 3 2 1)))
  (print (delete 2 v)))
(print (delete #\b (copy-seq "abcb")))
(print (delete 1 (vector 1 2 1 3) :count 1 :from-end t))
