(dotimes (i 4) (princ i)) (terpri) (print (dotimes (i 3 i))) (print (let ((s 0)) (dotimes (i 101 s) (setq s (+ s i)))))
