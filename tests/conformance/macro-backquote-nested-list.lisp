(let ((a 'q)) (print `((,a) ((,a))))) (print `(1 ,(+ 1 1) ,@(list 3 4)))
