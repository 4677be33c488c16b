(format t "~,2e ~,3e~%" 1/4 100)
