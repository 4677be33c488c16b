(print (catch 'tag (throw 'tag 1) 2)) (print (catch 'tag 3)) (defun thrower () (throw 'deep 'thrown)) (print (catch 'deep (list (thrower))))
