(defmacro m (a &optional (b 2) &key (c 3)) `(list ,a ,b ,c)) (print (m 1)) (print (m 1 5 :c 7))
