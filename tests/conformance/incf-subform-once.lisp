(let ((l (list 0 0 0)) (i 0)) (incf (nth (prog1 i (setq i (+ i 1))) l) 5) (print (list l i)))
