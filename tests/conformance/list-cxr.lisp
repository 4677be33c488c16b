(let ((l '((1 2) (3 4) 5 6))) (print (list (caar l) (cadr l) (cdar l) (cddr l) (caddr l) (cdddr l) (caadr l) (cadar l))))
