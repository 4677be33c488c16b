(format t "~1[a~;b~;c~] ~#[none~;one~;two~:;many~]~%" 'x 'y)
(format t "~#[none~;one~;two~:;many~]~%")
(format t "~v[a~;b~;c~]~%" 2)
