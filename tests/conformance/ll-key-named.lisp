(defun f (&key ((:width w) 1) ((:height h) 2)) (* w h)) (print (f)) (print (f :width 5)) (print (f :height 3 :width 4))
