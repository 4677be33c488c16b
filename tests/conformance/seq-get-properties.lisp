(print (multiple-value-list (get-properties '(:a 1 :b 2 :c 3) '(:c :b))))
(print (multiple-value-list (get-properties '(:a 1) '(:z))))
