(defvar *p* 'global) (defun show () *p*) (defun with-p (*p*) (show)) (print (with-p 'param)) (print (show))
