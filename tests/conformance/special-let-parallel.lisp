(defvar *y* 1) (print (let ((*y* 10) (z *y*)) (list *y* z)))
