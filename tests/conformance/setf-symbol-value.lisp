(defvar *sv* 1) (setf (symbol-value '*sv*) 5) (print *sv*)
