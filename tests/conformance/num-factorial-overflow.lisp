;; expected output written by hand: SBCL has bignums, dessin signals integer overflow
(defun fact (n) (if (< n 2) 1 (* n (fact (- n 1)))))
(print (handler-case (fact 21) (arithmetic-error () 'overflow)))
(print (fact 20))
