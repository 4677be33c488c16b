(print (append '(1 2) '(3) nil '(4 5))) (print (append)) (print (append '(1) 2)) (let ((tail (list 9))) (print (eq (cdr (append '(1) tail)) tail)))
