;; miser mode: with *print-miser-width* set, a block starting within that many columns of
;; the margin breaks every fill newline and ignores indentation
(defvar *form* '(let ((a 1) (b 2)) (if (> x y) (+ a b x y 1000000 2000000 3000000) (list a b x y 1000000 2000000))))
(let ((*print-miser-width* 40))
  (terpri)
  (princ "0123456789012345678901234567890123456789012")
  (prin1 *form*)
  (terpri)
  (princ "0123456789012345678901234567890123456789012")
  (prin1 '(a b c d e f g h i j k l m n o p q r s t u v w x y z a b c d e f g h i j k l m n))
  (print *form*))
(let ((*print-miser-width* 70))
  (print '(defun foo (x y) (let ((a 1) (b 2)) (when (> x y) (print a) (setq x 1 y 2)) (list a b x y 1000000 2000000)))))
