(defvar *g* nil) (defun set-g (v) (setq *g* v)) (set-g 'set) (print *g*)
