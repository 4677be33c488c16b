(format t "~d item~:p, ~d item~:p, ~d item~:p~%" 0 1 2)
(format t "~d cit~:@p ~d cit~:@p~%" 1 3)
(format t "~p~p~%" 1 2)
