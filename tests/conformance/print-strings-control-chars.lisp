(prin1 "tab	here")
(terpri)
(prin1 "two
lines")
(terpri)
(prin1 "")
(terpri)
