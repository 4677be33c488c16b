(loop for (name count size) in '(("arm" 12 0.5) ("leg" 7 12.25) ("head" 40 1e-3))
      for i from 1
      do (format t "~2d. ~8a~4d~10,3f~12,2e~%" i name count size size))
(format t "~{~a~^ | ~}~%" (loop for i below 5 collect (format nil "~,1f" (/ i 3))))
