(format t "~:[no~;yes~] ~:[no~;yes~] ~:[no~;yes~]~%" nil t 0)
