(defmacro my-unless (test &body body) `(if ,test nil (progn ,@body))) (print (my-unless nil 1 2)) (print (my-unless t 1))
