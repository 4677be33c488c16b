(format t "[~10,3,2,'-a]~%" "ab")
(format t "[~5,,,'*a][~5,,,'*@a]~%" "ab" "ab")
(format t "[~,,2a]~%" "ab")
(format t "[~7,4a]~%" "ab")
