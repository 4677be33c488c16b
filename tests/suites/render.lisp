;;; Pictures from Lisp (README "Pictures"): render, write-svg, pick, and their bad arguments.
;;; Pixel-level checks of the rasterizer are in the C unit tests; these check the binding.

(defun tmp (name) (format nil "/tmp/dessin-render-~a-~a" (get-internal-real-time) name))

(defun square (z)
  (plate (list (list 0 0 z) (list 1 0 z) (list 1 1 z) (list 0 1 z))))

(defun cube () (skin (list (square 0) (square 1)) :name "cube"))

(defun first-line (path)
  (with-open-file (f path) (read-line f nil "")))

(deftest render-writes-a-png ()
  (let ((path (tmp "cube.png")))
    (is-equal path (render (cube) path :width 64 :height 48))
    (is (probe-file path))
    ;; the PNG signature: \211 P N G \r \n
    (is (search "PNG" (first-line path)))))

(deftest render-writes-a-ppm-by-extension ()
  (let ((path (tmp "cube.ppm")))
    (render (cube) path :width 32 :height 16 :samples 1)
    (is-equal "P6" (first-line path))))

(deftest render-options ()
  (let ((c (cube)))
    (is (render c (tmp "a.png") :width 40 :height 40 :view :three-quarter :shading :flat
                :color '(0.8 0.2 0.2) :background '(1 1 1) :wireframe t :samples 1))
    (is (render (subdivide c 2) (tmp "b.png") :width 40 :height 40 :overlay c :azimuth 30
                :elevation 20 :fov 0))
    (is (render c (tmp "c.png") :width 40 :height 40 :color (lambda (name) (declare (ignore name)) '(0 0 1))))
    (is (render c (tmp "d.png") :width 40 :height 40 :color :parts))))

(deftest render-bad-arguments-write-nothing ()
  (let ((path (tmp "bad.png")))
    (signals type-error (render (cube) path :width 0))
    (signals type-error (render (cube) path :width 16385))
    (signals error (render (cube) path :view :sideways))
    (signals type-error (render (cube) path :color '(2 0 0)))
    (signals program-error (render (cube) path :colour '(1 0 0)))
    (signals type-error (render 5 path))
    (is (not (probe-file path)))
    (signals file-error (render (cube) "/nonexistent-folder/x.png" :width 8 :height 8))))

(deftest svg-is-written ()
  (let ((path (tmp "cube.svg")))
    (write-svg (cube) path :view :three-quarter :hidden t)
    (is (search "<svg" (with-open-file (f path)
                         (let ((a (read-line f nil ""))) (concatenate 'string a (read-line f nil ""))))))))

(deftest pick-finds-the-vertex-drawn-there ()
  ;; seen from the front (from +y), with orthographic projection, the cube fills the
  ;; middle; the picture's top-left corner region shows the cube's top front-left
  ;; ... so pick at the centre of the picture gives a front vertex or nothing
  (let* ((c (cube))
         (v (pick c 0 0 :width 100 :height 100 :fov 0)))
    (is (or (null v) (integerp v))))
  (let* ((c (cube))
         (all (loop for x from 0 below 100 by 5
                    append (loop for y from 0 below 100 by 5
                                 for v = (pick c x y :width 100 :height 100 :view :three-quarter)
                                 when v collect v))))
    ;; from three-quarters above, seven of the cube's eight corners are visible
    (is-equal 7 (length (remove-duplicates all)))))

(deftest frame-places-the-camera ()
  ;; a frame equal to the solid's own box changes nothing; a frame twice as wide moves the
  ;; picture of every vertex, and the vertex found at a pixel follows it
  (let* ((c (cube))
         (box (solid-bounds c))
         (alone (loop for x from 0 below 100 by 10
                      collect (pick c x 50 :width 100 :height 100 :fov 0 :view :three-quarter)))
         (same (loop for x from 0 below 100 by 10
                     collect (pick c x 50 :width 100 :height 100 :fov 0 :view :three-quarter
                                          :frame box))))
    (is-equal '((0.0 0.0 0.0) (1.0 1.0 1.0)) box)
    (is-equal alone same))
  (let ((path (tmp "framed.png")))
    (is-equal path (render (cube) path :width 40 :height 40 :frame '((0 0 0) (4 4 4))))
    (is (probe-file path)))
  (let ((path (tmp "badframe.png")))
    (signals type-error (render (cube) path :frame 5))
    (signals type-error (render (cube) path :frame '((0 0 0))))
    (signals type-error (render (cube) path :frame '((1 1 1) (0 0 0))))
    (signals type-error (render (cube) path :frame '((0 0 0) (1 1 "x"))))
    (is (not (probe-file path)))))

(deftest write-apng-writes-an-animation ()
  (let ((path (tmp "anim.png")) (c (cube)))
    (is-equal path (write-apng (list c (subdivide c 1) (subdivide c 2)) path :width 48 :height 32
                               :delay 0.25 :view :three-quarter))
    (is (probe-file path))
    (is (search "PNG" (first-line path)))
    (is-equal path (write-apng (list c) path :width 16 :height 16 :delay 0))))

(deftest write-apng-bad-arguments-write-nothing ()
  (let ((path (tmp "bad-anim.png")) (c (cube)))
    (signals type-error (write-apng nil path))
    (signals type-error (write-apng c path))
    (signals type-error (write-apng (list c 7) path))
    (signals type-error (write-apng (list c) path :delay -1))
    (signals type-error (write-apng (list c) path :delay 70))
    (signals type-error (write-apng (list c) path :delay "slow"))
    (signals type-error (write-apng (list c) path :width 0))
    (signals program-error (write-apng (list c) path :hidden t))
    (is (not (probe-file path)))))

(deftest png-level-chooses-the-compression ()
  (let ((c (subdivide (cube) 2)) (sizes nil))
    (dotimes (level 5)
      (let ((path (tmp (format nil "level-~a.png" level))))
        (let ((*png-level* level)) (render c path :width 64 :height 64))
        (with-open-file (f path :element-type '(unsigned-byte 8))
          (push (file-length f) sizes))))
    (setf sizes (reverse sizes))
    ;; stored: at least the raw bytes, 64 rows of 1 + 64 x 3
    (is (>= (first sizes) (* 64 193)))
    (is (< (second sizes) (first sizes)))
    (signals type-error (let ((*png-level* 5)) (render c (tmp "x.png") :width 8 :height 8)))
    (signals type-error (let ((*png-level* :fast)) (render c (tmp "y.png") :width 8 :height 8)))))
