(format t "[~10@a]~%" "abc")
(format t "[~5@a]~%" 7)
(format t "[~2@a]~%" "toolong")
