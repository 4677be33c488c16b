(format t "~e ~e~%" 1e100 1e-100)
(format t "~,3e ~,3e~%" 6.02e23 1.6e-19)
(format t "~e~%" 1.7976931348623157e308)
