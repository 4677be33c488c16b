(let ((stack nil)) (push 1 stack) (push 2 stack) (print stack) (print (pop stack)) (print stack))
