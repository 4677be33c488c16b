(defun make-adder-form (n) `(lambda (x) (+ x ,n))) (defmacro adder (n) (make-adder-form n)) (print (funcall (adder 5) 10))
