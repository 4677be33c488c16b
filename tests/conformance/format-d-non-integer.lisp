(format t "~d|~d|~d|~d~%" 1.5 'foo "str" 1/3)
(format t "[~5d]~%" 'foo)
