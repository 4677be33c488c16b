(print (list (equal '(1 (2)) '(1 (2))) (equal "ab" "ab") (equal "ab" "AB") (equal 1 1.0) (equal '(1 . 2) '(1 . 2)) (equal #(1) #(1))))
