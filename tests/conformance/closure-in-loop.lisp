(let ((fns nil)) (dolist (i '(1 2 3)) (push (lambda () (* i 10)) fns)) (print (mapcar #'funcall fns)))
