;;; Mesh and model files from Lisp (README "Files").

(defun hexz (z &key control)
  (regular-plate 6 1.0 :center (list 0 0 z) :control control))

(defun tmp (name) (format nil "/tmp/dessin-test-~a-~a" (get-internal-real-time) name))

(deftest off-round-trip ()
  (let* ((s (subdivide (skin (list (hexz 0) (hexz 1.3))) 2))
         (path (tmp "a.off")))
    (write-off s path)
    (let ((r (read-off path)))
      (is-equal (solid-vertices s) (solid-vertices r))
      (is-equal (solid-faces s) (solid-faces r))
      (is-equal 1 (length (solid-parts r))))))

(deftest obj-round-trip ()
  (let* ((s (subdivide (skin (list (hexz 0) (hexz 1.7))) 1))
         (path (tmp "a.obj")))
    (write-obj s path :normals t)
    (let ((r (read-obj path)))
      (is-equal (solid-vertices s) (solid-vertices r))
      (is-equal (solid-faces s) (solid-faces r)))))

(deftest other-writers-make-files ()
  (let ((s (skin (list (hexz 0) (hexz 1)))))
    (is (probe-file (write-ply s (tmp "a.ply"))))
    (is (probe-file (write-ply s (tmp "b.ply") :binary t)))
    (is (probe-file (write-stl s (tmp "a.stl"))))))

(deftest malformed-off-is-a-file-error ()
  (let ((path (tmp "bad.off")))
    (with-open-file (f path :direction :output :if-exists :supersede)
      (format f "OFF~%3 1 0~%0 0 0~%1 0 0~%0 1 zero~%3 0 1 2~%"))
    (is-equal "file-error"
              (handler-case (progn (read-off path) "no error")
                (file-error () "file-error")))
    (is (search "line 5" (handler-case (read-off path) (error (e) (format nil "~a" e)))))))

(deftest failed-write-is-a-file-error ()
  (signals file-error (write-off (skin (list (hexz 0) (hexz 1))) "/nonexistent-folder/x.off")))

(defun arm-muscle (axis degrees)
  (declare (ignore axis))
  (list :child-shift (* 0.01 degrees)))

(deftest save-and-load-model ()
  (let* ((arm (glue (skin (list (hexz 0) (hexz 4 :control t) (hexz 8)) :name "upper")
                    (null-solid (hexz 10) :name "elbow" :muscle 'arm-muscle)
                    (skin (list (hexz 12) (hexz 16 :control t) (hexz 20)) :name "fore")))
         (path (tmp "arm.lisp")))
    (rotate-joint arm "elbow" :y 50)
    (save-model arm path)
    (let ((b (load-model path)))
      (is-equal (solid-vertices arm) (solid-vertices b))
      (is-equal (solid-faces arm) (solid-faces b))
      (is-equal (solid-parts arm) (solid-parts b))
      (is-equal (solid-joints arm) (solid-joints b))
      (is-equal 50 (joint-angle b "elbow" :y))
      ;; the loaded solid poses like the original
      (rotate-joint arm "elbow" :y 80)
      (rotate-joint b "elbow" :y 80)
      (is-equal (solid-vertices arm) (solid-vertices b)))))

(deftest load-model-of-garbage-is-a-file-error ()
  (let ((path (tmp "junk.lisp")))
    (with-open-file (f path :direction :output :if-exists :supersede)
      (format f "(:dessin-model 1 :name \"x\" :rest ((0 0 0)))~%"))
    (signals file-error (load-model path))))
