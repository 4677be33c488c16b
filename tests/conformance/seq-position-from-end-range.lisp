(print (position 1 '(1 0 1 0 1) :from-end t :end 4))
(print (position 1 '(1 0 1 0 1) :start 1 :end 3))
(print (position 1 #(1 0 1 0 1) :from-end t :start 1 :end 4))
(print (position 0 "" ))
