(format t "a~
              b~:
   c~@
     d~%")
(format t "one ~
     two~%")
