(prin1 #\a) (princ #\a) (prin1 #\Space) (princ #\Space) (prin1 #\Newline) (terpri)
