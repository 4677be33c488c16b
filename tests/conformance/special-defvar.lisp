(defvar *a* 1) (defun get-a () *a*) (print (get-a)) (print (let ((*a* 2)) (get-a))) (print (get-a))
