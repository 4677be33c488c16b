(print (remove 1 #(1 2 1 2 1) :from-end t :count 2))
(print (remove-if #'evenp #(1 2 3 4 5 6) :start 2 :end 5))
(print (remove #\s "mississippi" :count 2))
(print (remove-if-not #'alpha-char-p "a-b_c"))
