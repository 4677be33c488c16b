(print (probe-file "/tmp/dessin-this-file-does-not-exist-424242.txt"))
(print (handler-case (open "/tmp/dessin-this-file-does-not-exist-424242.txt")
         (file-error () 'file-error)))
(print (open "/tmp/dessin-this-file-does-not-exist-424242.txt" :if-does-not-exist nil))
