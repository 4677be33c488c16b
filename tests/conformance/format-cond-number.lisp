(dotimes (i 4) (format t "~[zero~;one~;two~]|" i))
(terpri)
(format t "~[a~;b~:;other~] ~[a~;b~:;other~]~%" 1 7)
(format t "~-1[a~;b~]|~%")
