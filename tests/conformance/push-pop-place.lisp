(let ((l (list nil 'x))) (push 'a (car l)) (push 'b (car l)) (print l) (print (pop (car l))) (print l))
