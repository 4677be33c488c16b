(let ((k 3)) (flet ((scale (x) (* k x))) (print (scale 5))))
