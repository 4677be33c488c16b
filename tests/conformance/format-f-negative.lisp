(dolist (x '(-1.0 -0.001 -123.456 -1e10 -0.5))
  (format t "~f ~,2f ~9,2f ~e|~%" x x x x))
