;;; expt with zeros: 0^0 is 1, a zero base to a float zero power is an arithmetic error
;;; (undefined in CL), a zero base to a negative power divides by zero
(dolist (p '((0 0) (0 0.0) (0.0 0) (0.0 0.0) (0 1.0) (0.0 1.5) (0 3) (0.0 2) (2 0.0) (1/2 0.0) (-2.5 0)))
  (print (list p (handler-case (expt (first p) (second p))
                   (division-by-zero () :division-by-zero)
                   (arithmetic-error () :arithmetic-error)))))
(dolist (p '((0 -1) (0.0 -1) (0 -1.0) (0.0 -0.5)))
  (print (list p (handler-case (expt (first p) (second p))
                   (division-by-zero () :division-by-zero)
                   (arithmetic-error () :arithmetic-error)))))
