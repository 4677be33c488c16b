(let ((balance 100)) (defun deposit (x) (setq balance (+ balance x))) (defun balance () balance)) (deposit 50) (print (balance))
