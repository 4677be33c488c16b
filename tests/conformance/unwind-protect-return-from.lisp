(defun f () (block b (unwind-protect (return-from b 'ret) (princ "c1 ")))) (print (f))
