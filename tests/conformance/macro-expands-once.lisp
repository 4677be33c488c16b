(defvar *count* 0) (defmacro counted () (setq *count* (+ *count* 1)) 'x) (defun use-it (x) (counted)) (use-it 1) (use-it 2) (print *count*)
