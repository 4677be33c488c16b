(print 'last)
; no newline after this comment
