(print (funcall 'car '(1 2))) (print (mapcar 'car '((1) (2)))) (print (functionp #'car)) (print (functionp 'car))
