(defun defined-fn () 1) (print (mapcar (lambda (s) (not (null (fboundp s)))) '(defined-fn car no-such-fn-xyz if)))
