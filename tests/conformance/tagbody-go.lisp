(let ((i 0) (acc nil)) (tagbody top (when (< i 3) (push i acc) (setq i (+ i 1)) (go top))) (print acc))
