(defvar *s* 'top) (defun show () *s*) (let ((*s* 'bound)) (setq *s* 'changed) (print (show))) (print (show))
