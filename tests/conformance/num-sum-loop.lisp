(let ((s 0)) (dotimes (i 101) (setq s (+ s i))) (print s))
(let ((s 0)) (dotimes (i 10) (setq s (+ s 1/10))) (print s))
(let ((s 0.0)) (dotimes (i 10) (setq s (+ s 0.1))) (print s))
