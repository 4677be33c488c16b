(print (loop for c across "hello" for i from 0 when (char= c #\l) collect i))
