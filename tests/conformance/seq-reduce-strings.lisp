(print (reduce (lambda (a b) (concatenate 'string a b)) '("a" "b" "c")))
(print (reduce (lambda (a b) (concatenate 'string a b)) '("a" "b" "c") :from-end t :initial-value "!"))
(print (reduce #'+ (list 1/2 1/3 1/6)))
(print (reduce #'+ '(0.1 0.2 0.3)))
