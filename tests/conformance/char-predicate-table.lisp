(let ((s "aZ3 _"))
  (dotimes (i (length s))
    (let ((c (char s i)))
      (format t "~s~:[ -~; alpha~]~:[ -~; upper~]~:[ -~; lower~]~:[ -~; digit~]~%"
              c (alpha-char-p c) (upper-case-p c) (lower-case-p c) (digit-char-p c)))))
