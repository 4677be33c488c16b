(format t "~~ ~3~ x~%")
