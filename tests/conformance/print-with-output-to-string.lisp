(print (with-output-to-string (s) (princ 'abc s) (write-string " def" s) (terpri s)))
