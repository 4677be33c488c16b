(print (symbolp (gensym)))
(print (eq (gensym) (gensym)))
