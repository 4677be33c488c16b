(write-string "abc") (write-string "defgh" nil :start 1 :end 3) (terpri) (write-line "line") (write-line "xyz" *standard-output* :start 1)
