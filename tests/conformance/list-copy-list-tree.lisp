(let* ((l (list 1 (list 2 3))) (c (copy-list l)) (tr (copy-tree l))) (print (list (equal l c) (eq (cadr l) (cadr c)) (eq (cadr l) (cadr tr)) (equal l tr))))
