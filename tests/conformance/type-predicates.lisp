(print (list (symbolp 'a) (symbolp nil) (symbolp 1) (stringp "s") (characterp #\a) (numberp 1.0) (functionp #'car) (vectorp #(1)) (keywordp :k) (keywordp 'k)))
