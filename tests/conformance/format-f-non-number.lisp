(format t "[~f][~6f]~%" 'foo "ab")
