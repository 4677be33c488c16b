(defmacro swap (a b) (let ((tmp (gensym))) `(let ((,tmp ,a)) (setq ,a ,b) (setq ,b ,tmp)))) (let ((x 1) (tmp 2)) (swap x tmp) (print (list x tmp)))
