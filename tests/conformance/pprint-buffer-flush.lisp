;; a line far past the margin fills SBCL's buffer, which is then written out as it stands: a
;; blank written out that way stays at the end of its line when the line breaks just after it
(defun nest (n x) (if (= n 0) x (list (nest (- n 1) x))))
(dolist (k '(90 100 110 120 130 140))
  (let ((*print-right-margin* 40))
    (print (nest k (vector "a longer string here" 'alpha "a longer string here" 'beta-gamma "another string" 'delta 'epsilon "x" 'zeta-eta-theta)))))
