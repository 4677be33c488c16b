(print (remove 1 '(1 2 1 3 1) :start 1))
(print (remove 1 '(1 2 1 3 1) :end 3))
(print (remove 1 '(1 2 1 3 1) :start 1 :end 4))
(print (remove #\a "aaaa" :start 1 :end 3))
