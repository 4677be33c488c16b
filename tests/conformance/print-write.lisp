(write "w") (terpri) (write "w" :escape nil) (terpri) (write '(1 "x") :stream *standard-output*) (terpri)
