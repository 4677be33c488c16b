(defun f (&key a &allow-other-keys) a) (print (f :a 1 :z 2)) (defun g (&key a) a) (print (g :a 3 :b 4 :allow-other-keys t))
