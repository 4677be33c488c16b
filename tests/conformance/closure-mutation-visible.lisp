(let* ((x 1) (get (lambda () x)) (set (lambda (v) (setq x v)))) (funcall set 42) (print (funcall get)) (print x))
