;; doubles exactly halfway between two 17-digit decimals print rounded up
(print 31206290569411.5625)
(print 1864168644624103.25)
(print 1336255139380898.25)
(print 0.5)
(print 2.5)
