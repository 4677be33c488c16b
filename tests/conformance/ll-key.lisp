(defun f (&key a (b 2) (c 3 c-p)) (list a b c c-p)) (print (f)) (print (f :a 1)) (print (f :c 9 :a 0)) (print (f :b nil))
