(defun g () 'global) (print (flet ((g () 'local)) (g))) (print (g))
