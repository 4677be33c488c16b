(defun find-first-even (l) (dolist (x l) (when (evenp x) (return-from find-first-even x))) nil) (print (find-first-even '(1 3 4 5 6))) (print (find-first-even '(1 3)))
