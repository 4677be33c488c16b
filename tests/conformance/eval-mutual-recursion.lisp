(defun my-even (n) (if (= n 0) t (my-odd (- n 1)))) (defun my-odd (n) (if (= n 0) nil (my-even (- n 1)))) (print (list (my-even 10) (my-odd 7) (my-even 3)))
