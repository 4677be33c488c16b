(format t "~c|~:c|~@c|~:c|~c~%" #\a #\Space #\a #\b #\Z)
(format t "~:c ~:c~%" #\Newline #\Tab)
