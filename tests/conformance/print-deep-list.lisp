;; a moderately deep nesting prints whole
(let ((x nil)) (dotimes (i 30) (setq x (list x))) (print x))
