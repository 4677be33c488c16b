;; code layouts: defun, let, if
(print '(defun foo (x y) (let ((a 1) (b 2)) (if (> x y) (+ a b x y 1000000 2000000 3000000) (list a b x y 1000000 2000000)))))
(print '(defun f (x) x))
(print '(defun f () (g)))
(print '(defun f (a &optional (b 2) &rest r &key (c 3) ((:dd d) 4)) (list a b c d r)))
(print '(defun long-function-name-here (alpha beta gamma delta epsilon zeta eta theta iota kappa) (+ alpha beta)))
