;;; Every geometry builtin, and a sample of the standard ones, called again and again with
;;; argument lists drawn by a fixed-seed generator from a pool of odd values (and from
;;; plausible ones, so that calls get past the first check): each call returns or signals
;;; an error naming the function, never a crash, and every solid that comes back is whole.
;;; Then the geometric corner cases one by one: degenerate plates, mismatched glue, bad
;;; connections, extreme poses, garbage from muscle functions, damaged model files.

(defvar *seed* 20261212)
(defun rnd (n)
  "A number in 0..N-1 from a linear congruential generator with a fixed seed."
  (setq *seed* (mod (+ (* *seed* 1103515245) 12345) 2147483648))
  (mod (floor *seed* 65536) n))
(defun pick-one (list) (nth (rnd (length list)) list))

(defvar *stamp* (get-internal-real-time))
(defun tmp (name) (format nil "/tmp/dessin-fuzz-~a-~a" *stamp* name))
(defvar *files* nil "Files the calls may have written, removed at the end.")

(defun hexz (z &key control (radius 1.0))
  (regular-plate 6 radius :center (list 0 0 z) :control control))

(defun make-limb (&rest joint-keys)
  "Two skinned parts through a joint, control plates on both sides."
  (glue (skin (list (hexz 0) (hexz 1 :control t) (hexz 2)) :name "upper")
        (apply #'null-solid (hexz 3) :name "elbow" joint-keys)
        (skin (list (hexz 4) (hexz 5 :control t) (hexz 6)) :name "fore")))

(defparameter *rest-volume* (solid-volume (make-limb)))

(defparameter *good-off* (tmp "good.off"))
(defparameter *good-obj* (tmp "good.obj"))
(defparameter *good-model* (tmp "good.model"))
(defparameter *junk-file* (tmp "junk.bin"))
(setq *files* (list *good-off* *good-obj* *good-model* *junk-file*))
(write-off (make-limb) *good-off*)
(write-obj (make-limb) *good-obj*)
(save-model (make-limb) *good-model*)
(with-open-file (s *junk-file* :direction :output :if-exists :supersede)
  (dotimes (i 300) (write-char (code-char (rnd 128)) s)))

(defun odd-values ()
  "Values no builtin expects in most of its places."
  (list nil t 0 -1 1 2 3 1.5 1/3 -7/2 most-positive-fixnum most-negative-fixnum
        1d300 -1d300 1d-300 "" "x" #\a '(1 2) '(0 0 0) '(1 2 3 4) '(1 . 2) #(1 2 3)
        (hexz 0) (make-limb) (null-solid (hexz 0)) (lambda (&rest r) r) #'car
        :x :bogus :start '(:x 1 :y) '((0 0 0) (0 0 0) (0 0 0)) (make-hash-table)))

(defun value-of (kind)
  "A plausible value of KIND, or now and then an odd one."
  ;; (never for a path: "x" and "" would be written in the current folder)
  (if (and (= 0 (rnd 4)) (not (member kind '(:path :read-path))))
      (pick-one (odd-values))
      (ecase kind
        (:plate (pick-one (list (hexz (rnd 3)) (regular-plate (+ 3 (rnd 5)) 2.0)
                                (plate '((0 0 0) (1 0 0) (0 1 0))))))
        ;; (a short tube above the limb, so that glue has solids in their places to join)
        (:solid (pick-one (list (make-limb) (skin (list (hexz 7) (hexz 8))) (skin (list (hexz 0) (hexz 1)))
                                (null-solid (hexz 0)) (subdivide (skin (list (hexz 0) (hexz 2)))))))
        (:limb (pick-one (list (make-limb) (make-limb) (make-limb) (skin (list (hexz 0) (hexz 1))))))
        (:joint (pick-one '("elbow" "elbow" "ELBOW" elbow "upper" "nope")))
        (:point (pick-one (list '(0 0 0) '(1 2 3) #(0 0 1) '(1d300 0 0) '(0.5 -0.5 1/3))))
        (:real (pick-one '(0 1 -1 2.5 1/3 90 -45 1d6 1d-6 1d300 -1d300)))
        (:count (pick-one '(0 1 2 3 6 8 -1 10001)))
        (:level (pick-one '(0 1 2 -1 65)))
        (:index (pick-one '(0 1 5 -1 40 100000)))
        (:axis (pick-one '(:x :y :z :x :y (0 0 1) (1 1 0) (0 0 0) :w)))
        (:points (pick-one '(((0 0 0) (1 0 0) (0 1 0)) ((0 0 0) (2 0 0) (2 2 1) (0 2 1))
                             ((1 1 1) (1 1 1) (1 1 1)) ((0 0 0) (1 0 0) (2 0 0)) (#(0 0 0) #(1 0 0) #(0 1 0)))))
        (:name (pick-one '("elbow" "elbow" "Elbow" elbow "upper" "fore" "start" "end" "nope" :start)))
        (:plates (pick-one (list (list (hexz 0) (hexz 1)) (list (hexz 0) (hexz 1) (hexz 2))
                                 (list (hexz 0) (regular-plate 4 1.0 :center '(0 0 1)))
                                 (list (hexz 0)) nil)))
        (:faces (pick-one '((0) (0 1) (2 3) (0 0) (1000) nil (0 . 1))))
        (:settings (pick-one '((("elbow" :x 30)) (("elbow" :y -1d6)) (("nope" :x 1)) ((1 2 3)))))
        (:read-path (pick-one (list *good-off* *good-obj* *good-model* *good-off* *good-obj* *good-model*
                                    "" "/nonexistent-folder/x.off" (tmp "none.off") *junk-file*)))
        (:path (let ((p (tmp (format nil "~d.~a" (rnd 3) (pick-one '("obj" "off" "ply" "stl" "png" "ppm" "svg" "model"))))))
                 (push p *files*)
                 (pick-one (list p p p "" "/nonexistent-folder/x.off" *junk-file*))))
        (:part (pick-one '("upper" "fore" "FORE" upper "nope")))
        (:ring (pick-one '(0 1 2 0 1 2 100000)))
        (:any (pick-one (odd-values))))))

;; (name positional-kinds keywords)
(defparameter *geometry-calls*
  '((plate (:points) (:center :control)) (regular-plate (:count :real) (:center :normal :radius-y :start-angle :control))
    (plate-points (:plate) ()) (plate-center (:plate) ()) (plate-size (:plate) ())
    (plate-normal (:plate) ()) (plate-control-p (:plate) ()) (resample-plate (:plate :count) ())
    (translate (:any :real :real :real) ()) (scale (:any :real) (:center)) (rotate (:any :axis :real) (:center))
    (skin (:plates) (:name :caps :align))
    (null-solid (:plate) (:name :pivot :coefficient :muscle :axes :limits :volume-level))
    (glue (:solid :solid) (:at)) (connection (:solid :faces) (:name)) (rename-face (:solid :name :name) ())
    (subdivide (:solid :level) (:scheme))
    (solid-parts (:solid) ()) (solid-joints (:solid) ()) (solid-vertex-count (:solid) ())
    (solid-face-count (:solid) ()) (solid-edge-count (:solid) ()) (solid-vertices (:solid) ())
    (solid-faces (:solid) ()) (solid-face-names (:solid) ()) (solid-volume (:solid) ())
    (solid-area (:solid) ()) (solid-centroid (:solid) ()) (solid-bounds (:solid) ()) (solid-euler (:solid) ())
    (faces-near (:solid :point :real) ()) (nearest-vertex (:solid :point) ())
    (faces-between-rings (:limb :part :ring :ring) (:from :to))
    (rotate-joint (:limb :joint :axis :real) (:method)) (pose (:limb :settings) ())
    (joint-angle (:limb :joint :axis) ()) (reset-pose (:limb) ()) (joint-region-volume (:limb :joint) ())
    (move-vertex (:limb :index :real :real :real) ()) (skin-weights (:limb) (:falloff))
    (write-obj (:solid :path) (:normals)) (write-off (:solid :path) ()) (write-ply (:solid :path) (:binary))
    (write-stl (:solid :path) ()) (read-off (:read-path) ()) (read-obj (:read-path) ())
    (save-model (:solid :path) ()) (load-model (:read-path) ())
    (render (:solid :path) (:width :height :view :azimuth :elevation :distance :fov :shading :color
                            :background :wireframe :overlay :samples))
    (pick (:solid :real :real) (:view :width :height)) (write-svg (:solid :path) (:view :hidden))))

(defun keyword-value (key)
  (case key
    ((:width :height) (pick-one '(1 2 16 0 -1 16385 most-positive-fixnum 1.5)))
    (:samples (pick-one '(1 2 0 5)))
    ((:from :to) (pick-one '(0 1 2 5 -1 -9)))
    (:view (pick-one '(:front :top :three-quarter :bogus nil)))
    (:scheme (pick-one '(:doo-sabin :catmull-clark :bogus)))
    (:method (pick-one '(:plates :lbs :bogus)))
    (:muscle (pick-one (list (lambda (axis angle) (declare (ignore axis)) (list :parent-shift (/ angle 90)))
                             (lambda (axis angle) (declare (ignore axis angle)) "not a plist")
                             (lambda (axis angle) (declare (ignore axis)) (list :child-scale (* angle 1d300)))
                             'no-such-muscle 5)))
    (:center (value-of :point)) (:pivot (value-of :point)) (:normal (value-of :axis))
    (:axes (pick-one '((:x) (:x :y :z) :w nil)))
    (:limits (pick-one '(((:x -90 90)) ((:x 90 -90)) 5 ((:q 1 2)))))
    (:volume-level (pick-one '(0 1 9 -1)))
    (:name (pick-one '("a" "" :b 5)))
    (:at (value-of :name))
    ((:color :background) (pick-one '((0.5 0.5 0.5) (2 0 0) :parts "red")))
    (:overlay (value-of :solid))
    (t (value-of :real))))

(defun argument-list (kinds keys)
  "Positional arguments of KINDS (now and then one short or one extra), then some keywords:
valid ones, :bogus, or a dangling one."
  (let ((args (mapcar #'value-of kinds)))
    (case (rnd 12)
      (0 (setq args (butlast args)))
      (1 (setq args (append args (list (value-of :any))))))
    (when keys
      (dotimes (i (rnd 3))
        (let ((k (pick-one keys)))
          (setq args (append args (list k (keyword-value k))))))
      (case (rnd 10)
        (0 (setq args (append args (list :bogus 1))))
        (1 (setq args (append args (list (pick-one keys)))))))
    args))

(defun solid-whole-p (s)
  "The solid's faces index its vertices, have 3 or more of them, and its counts agree."
  (let ((nv (solid-vertex-count s)) (faces (solid-faces s)))
    (and (= nv (length (solid-vertices s)))
         (= (solid-face-count s) (length faces))
         (every (lambda (f) (and (>= (length f) 3)
                                 (every (lambda (i) (and (integerp i) (<= 0 i) (< i nv))) f)))
                faces)
         (every (lambda (p) (and (= 3 (length p)) (every #'realp p))) (solid-vertices s)))))

(defun result-whole-p (v)
  (cond ((typep v 'solid) (solid-whole-p v))
        ((typep v 'plate) (and (>= (plate-size v) 3) (= (plate-size v) (length (plate-points v)))))
        (t t)))

(defun call-counting (fn args tally &optional also-named)
  "Call FN on ARGS; TALLY is a vector #(returned errors storage unnamed broken). An error's
message must name FN (or ALSO-NAMED) when it is about the arguments (type-error,
program-error); a solid or plate that comes back must be whole."
  (let ((v (handler-case (progn (incf (aref tally 0)) (list (apply fn args)))
             (storage-condition () (decf (aref tally 0)) (incf (aref tally 2)) nil)
             (error (c)
               (decf (aref tally 0))
               (incf (aref tally 1))
               (let ((msg (format nil "~a" c)))
                 (when (and (or (typep c 'type-error) (typep c 'program-error))
                            (not (search (symbol-name fn) msg))
                            (not (and also-named (search also-named msg)))
                            ;; or a function it was given, which failed in its turn
                            (notany (lambda (a) (and (functionp a) (search "CAR" msg))) args))
                   (when (< (aref tally 3) 5) (format t "message without the function: ~s: ~a~%" fn msg))
                   (incf (aref tally 3))))
               nil))))
    (when (and v (not (ignore-errors (result-whole-p (first v)))))
      (incf (aref tally 4))
      (format t "broken result: ~s on ~s~%" fn args))))

(defparameter *calls-per-builtin* 60)

(defun tally-sum (a b) (map 'vector #'+ a b))

(deftest every-geometry-builtin-survives-odd-arguments ()
  (let ((total (vector 0 0 0 0 0)) (never-returned nil) (never-failed nil))
    (dolist (spec *geometry-calls*)
      (let ((tally (vector 0 0 0 0 0)))
        (dotimes (i *calls-per-builtin*)
          (call-counting (first spec) (argument-list (second spec) (third spec)) tally))
        (when (= 0 (aref tally 0)) (push (first spec) never-returned))
        (when (= 0 (aref tally 1)) (push (first spec) never-failed))
        (setq total (tally-sum total tally))))
    (format t "geometry builtins: ~d calls, ~d returned, ~d errors, ~d storage conditions~%"
            (* *calls-per-builtin* (length *geometry-calls*)) (aref total 0) (aref total 1) (aref total 2))
    (is-equal (* *calls-per-builtin* (length *geometry-calls*))
              (+ (aref total 0) (aref total 1) (aref total 2)))
    (is-equal nil never-failed)
    (is-equal nil never-returned)
    (is-equal 0 (aref total 3))
    (is-equal 0 (aref total 4))))

(defparameter *standard-calls*
  ;; (name min max): a sample of the standard functions, argument lists from the odd pool
  '((car 1 1) (cdr 1 1) (cons 2 2) (list 0 3) (append 0 3) (reverse 1 1) (length 1 1)
    (nth 2 2) (nthcdr 2 2) (last 1 2) (butlast 1 2) (subseq 2 3) (elt 2 2) (aref 2 2)
    (member 2 2) (assoc 2 2) (find 2 2) (position 2 2) (count 2 2) (remove 2 2) (reduce 2 2)
    (sort 2 2) (mapcar 2 3) (apply 2 3) (funcall 1 3) (+ 0 3) (- 1 3) (* 0 3) (/ 1 3)
    (mod 2 2) (rem 2 2) (floor 1 2) (round 1 2) (truncate 1 2) (expt 2 2) (sqrt 1 1)
    (log 1 2) (sin 1 1) (atan 1 2) (abs 1 1) (max 1 3) (min 1 3) (gcd 0 3) (lcm 0 3)
    (isqrt 1 1) (float 1 2) (1+ 1 1) (1- 1 1) (= 1 3) (< 1 3) (evenp 1 1)
    (string-upcase 1 1) (concatenate 1 3) (coerce 2 2) (char 2 2) (code-char 1 1)
    (char-code 1 1) (parse-integer 1 3) (read-from-string 1 3) (prin1-to-string 1 1)
    (string= 2 2) (equal 2 2) (equalp 2 2) (getf 2 3) (gethash 2 3) (make-list 1 3)
    (make-string 1 3) (make-array 1 3) (format 2 4) (symbol-name 1 1) (vector 0 3)
    (copy-list 1 1) (every 2 3) (some 2 3) (remove-duplicates 1 3) (intersection 2 2)
    (string-trim 2 2) (digit-char-p 1 2) (write-to-string 1 3) (identity 1 1)))

(deftest standard-functions-survive-odd-arguments ()
  (let ((tally (vector 0 0 0 0 0)) (n 0))
    (dolist (spec *standard-calls*)
      (dotimes (i 30)
        (let ((args nil))
          (dotimes (j (+ (second spec) (rnd (+ 1 (- (third spec) (second spec))))))
            (push (pick-one (odd-values)) args))
          ;; now and then a wrong count
          (when (= 0 (rnd 8)) (push (pick-one (odd-values)) args))
          (incf n)
          ;; a function argument that is not a function is reported by the call itself
          (call-counting (first spec) args tally "FUNCALL"))))
    (format t "standard functions: ~d calls, ~d returned, ~d errors, ~d storage conditions~%"
            n (aref tally 0) (aref tally 1) (aref tally 2))
    (is-equal n (+ (aref tally 0) (aref tally 1) (aref tally 2)))
    (is (> (aref tally 0) (floor n 8)))
    (is (> (aref tally 1) (floor n 2)))
    (is-equal 0 (aref tally 3))))

;;; ---- the corner cases one by one ----

(defun error-text (thunk)
  "The message of the error THUNK signals, or :none."
  (handler-case (progn (funcall thunk) :none)
    (error (c) (format nil "~a" c))))

(defmacro signals-naming (type name form)
  "FORM signals TYPE and the message names NAME."
  `(progn (signals ,type ,form)
          (is (search ,name (error-text (lambda () ,form))))))

(deftest degenerate-plates ()
  (signals-naming geometry-error "repeats" (plate '((1 1 1) (1 1 1) (1 1 1))))
  (signals-naming geometry-error "collinear" (plate '((0 0 0) (1 1 1) (2 2 2) (3 3 3))))
  (signals-naming geometry-error "point 2 repeats point 1" (plate '((0 0 0) (1 0 0) (1 0 0))))
  (signals-naming geometry-error "no area" (plate '((0 0 0) (1 0 0) (0 1 0) (1 1 0))))
  (signals-naming type-error "PLATE" (plate '((0 0 0) (1 0 0)  (0 1))))
  (signals-naming geometry-error "at least 3" (plate '((0 0 0) (1 0 0))))
  ;; a transform that rounds the points onto one another
  (signals-naming geometry-error "TRANSLATE" (translate (hexz 0) 1d308 1d308 1d308))
  (signals-naming geometry-error "SCALE" (scale (scale (hexz 0) 1d-200) 1d-200))
  ;; far apart is not repeated: a plate 1e300 across is a plate, its normal a unit vector
  (is-equal '(0.0 0.0 1.0) (plate-normal (plate '((1d300 0 0) (0 1d300 0) (-1d300 0 0)))))
  (is-equal '(0.0 0.0 1.0) (plate-normal (plate '((1d-300 0 0) (0 1d-300 0) (-1d-300 0 0)))))
  (is-equal 3 (plate-size (plate '((1d308 0 0) (1.5d308 1 0) (1d308 1d308 0)))))
  (is (every #'realp (plate-center (plate '((1d308 0 0) (1.5d308 1 0) (1d308 1d308 0))))))
  (signals-naming type-error "RESAMPLE-PLATE" (resample-plate (hexz 0) 100000))
  (is-equal 10000 (plate-size (resample-plate (hexz 0) 10000))))

(deftest glue-and-connection-misfits ()
  (let ((a (skin (list (hexz 0) (hexz 1))))
        (tri (skin (list (regular-plate 3 1.0 :center '(0 0 2)) (regular-plate 3 1.0 :center '(0 0 3))))))
    ;; different vertex counts: the trunk side is resampled; the result is one closed solid
    (let ((g (glue a tri)))
      (is (solid-whole-p g))
      (is-equal 2 (solid-euler g)))
    (signals-naming geometry-error "two joint solids" (glue (null-solid (hexz 0)) (null-solid (hexz 1))))
    (signals-naming geometry-error "no face named" (glue a tri :at "nowhere"))
    (signals-naming geometry-error "listed twice" (connection a '(2 2)))
    (signals-naming type-error "CONNECTION" (connection a '(1000)))
    (signals-naming type-error "CONNECTION" (connection a nil))
    ;; faces that are no disk: two side faces that share no edge, the band of all sides
    (signals-naming geometry-error "not connected" (connection a '(0 2)))
    (signals-naming geometry-error "more than one loop" (connection a '(0 1 2 3 4 5)))))

(deftest subdivision-corners ()
  (let ((n (null-solid (hexz 0))))
    ;; the joint solid alone is a closed two-faced polyhedron of volume 0
    (is-equal 0.0 (solid-volume n))
    (is (solid-whole-p (subdivide n 1)))
    ;; its ring vertices have valence 2: their two-sided V-faces are left out, so two
    ;; F-faces and six E-faces remain, and the result is still a closed solid
    (is-equal 8 (solid-face-count (subdivide n 1)))
    (is-equal 2 (solid-euler (subdivide n 3)))
    (is-equal (solid-face-count (subdivide (subdivide n 1) 1)) (solid-face-count (subdivide n 2))))
  (signals-naming geometry-error "boundary" (subdivide (skin (list (hexz 0) (hexz 1)) :caps nil)))
  (signals storage-condition (let ((*max-faces* 10)) (subdivide (make-limb) 1)))
  (signals-naming type-error "LEVELS" (subdivide (make-limb) 65)))

(deftest extreme-poses ()
  (let ((limb (make-limb)))
    (dolist (angle (list 1d6 -1d6 1d300 most-positive-fixnum 1/3 7200))
      (rotate-joint limb "elbow" :x angle)
      (is (solid-whole-p limb))
      ;; every pose keeps the volume: the control plates make up for the bend
      (is-near *rest-volume* (solid-volume limb) 1d-6))
    (pose limb '(("elbow" :x 1d6) ("elbow" :y -1d6) ("elbow" :z 1d300)))
    (is (solid-whole-p limb))
    (reset-pose limb)
    (is-near *rest-volume* (solid-volume limb) 1d-9)
    (signals-naming type-error "ROTATE-JOINT" (rotate-joint limb "elbow" :w 10))
    (signals-naming geometry-error "nope" (rotate-joint limb "nope" :x 10))))

(defun volume-after-bad-muscle (muscle)
  "Pose a limb whose muscle is MUSCLE: the error text, and whether the solid is unchanged."
  (let* ((limb (make-limb :muscle muscle))
         (before (solid-vertices limb))
         (text (error-text (lambda () (rotate-joint limb "elbow" :x 45)))))
    (list text (equal before (solid-vertices limb)))))

(defun flat-muscle (axis angle) (declare (ignore axis angle)) nil)

(deftest garbage-from-muscle-functions ()
  (dolist (case (list (list (lambda (a d) (declare (ignore a d)) "garbage") "not a property list")
                      (list (lambda (a d) (declare (ignore a d)) 5) "not a property list")
                      (list (lambda (a d) (declare (ignore a d)) '(:parent-shift)) "not a property list")
                      (list (lambda (a d) (declare (ignore a d)) '(:parent-shift "x")) "PARENT-SHIFT")
                      (list (lambda (a d) (declare (ignore a d)) '(:bogus 1)) "unknown key")
                      (list (lambda (a d) (declare (ignore a d)) '(:parent-scale 0)) "PARENT-SCALE")
                      (list (lambda (a d) (declare (ignore a d)) '(:child-scale -1)) "CHILD-SCALE")
                      (list (lambda (a d) (declare (ignore a)) (list :parent-shift (* d 1d300))) "elbow")
                      (list (lambda (a d) (declare (ignore a d)) '(:child-shift 1d300 :child-scale 1d300)) "elbow")
                      (list (lambda (a d) (declare (ignore a d)) (error "muscle says no")) "muscle says no")
                      (list (lambda () 1) "elbow")
                      (list 'no-such-muscle "NO-SUCH-MUSCLE")))
    (let ((r (volume-after-bad-muscle (first case))))
      (is (search (second case) (first r)))
      ;; the failed pose leaves the solid as it was
      (is (second r))))
  ;; (a muscle that poses its own solid again overflows the stack: tests/cli/bad-input.sh)
  ;; a muscle that edits and resets its solid, and one that collects garbage
  (let ((limb nil))
    (setq limb (make-limb :muscle (lambda (a d) (declare (ignore a d))
                                    (reset-pose limb) (subdivide limb 2) (make-list 10000) nil)))
    (rotate-joint limb "elbow" :x 30)
    (is (solid-whole-p limb))
    (is-equal 30 (joint-angle limb "elbow" :x))))

(deftest move-vertex-extremes ()
  (let ((limb (make-limb)))
    (signals-naming type-error "MOVE-VERTEX" (move-vertex limb -1 0 0 0))
    (signals-naming type-error "MOVE-VERTEX" (move-vertex limb (solid-vertex-count limb) 0 0 0))
    ;; a move that leaves no volume-keeping scale is refused and changes nothing
    (let ((before (solid-vertices limb)))
      (signals geometry-error (move-vertex limb 20 1d300 1d300 1d300))
      (is-equal before (solid-vertices limb)))
    ;; a vertex of the first part, far from the joint region, moves by 1d300 and back
    (move-vertex limb 0 1d300 0 0)
    (is (solid-whole-p limb))
    (is-equal 1d300 (first (first (solid-vertices limb))))
    ;; the nearest vertex to a far point is that vertex, not none
    (is-equal 0 (nearest-vertex limb '(1d308 0 0)))
    (is (member 0 (faces-near limb '(1d300 0 0) 1)))))

(deftest damaged-model-files ()
  (let ((path (tmp "limb.model")) (cut (tmp "cut.model")) (junk (tmp "junk.model")))
    (push path *files*) (push cut *files*) (push junk *files*)
    (save-model (make-limb) path)
    (let ((text (with-open-file (s path)
                  (let ((lines nil))
                    (loop for line = (read-line s nil) while line do (push line lines))
                    (format nil "~{~a~%~}" (reverse lines))))))
      (is (equal (solid-vertices (load-model path)) (solid-vertices (make-limb))))
      ;; every cut of the saved text is refused as a file-error, or (once the form is
      ;; complete) reads back whole
      (let ((refused 0) (loaded 0) (other 0))
        (loop for n from 0 below (length text) by (max 1 (floor (length text) 60))
              do (with-open-file (s cut :direction :output :if-exists :supersede)
                   (write-string (subseq text 0 n) s))
                 (handler-case (if (solid-whole-p (load-model cut)) (incf loaded) (incf other))
                   (file-error () (incf refused))
                   (error () (incf other))))
        (is (> refused 50))
        (is-equal 0 other)))
    ;; random printable text and random bytes
    (let ((refused 0) (other 0))
      (dotimes (k 40)
        (with-open-file (s junk :direction :output :if-exists :supersede)
          (dotimes (i (rnd 200))
            (write-char (if (evenp k)
                            (char "()(:dessin-model 1 :name \"x\" :vertices #(0.5 1/0 1e999 \"|#\\" (rnd 45))
                            (code-char (rnd 128)))
                        s)))
        (handler-case (progn (load-model junk) (incf other))
          (file-error (c) (when (search "LOAD-MODEL" (format nil "~a" c)) (incf refused)))
          (error () (incf other))))
      (is-equal 40 refused)
      (is-equal 0 other))))

(deftest render-at-the-limits ()
  (let ((limb (make-limb)) (png (tmp "r.png")))
    (push png *files*)
    (is-equal png (render limb png :width 1 :height 1))
    (is (probe-file png))
    (is-equal png (render limb png :width 16384 :height 1 :samples 1))
    (signals-naming type-error "WIDTH" (render limb png :width 16385 :height 1))
    (signals-naming type-error "HEIGHT" (render limb png :width 1 :height 0))
    (signals-naming type-error "WIDTH" (render limb png :width most-positive-fixnum))
    (signals-naming type-error "SAMPLES" (render limb png :width 4 :height 4 :samples 5))
    (signals-naming geometry-error "fov" (render limb png :width 4 :height 4 :fov 171))
    (signals-naming geometry-error "elevation" (render limb png :width 4 :height 4 :elevation 1d300))
    (is-equal png (render (scale limb 1d300) png :width 8 :height 8 :wireframe t))
    (is (integerp (pick limb 1d300 -1d300)))
    (signals-naming type-error "PICK" (pick limb 1 1 :width 0))))

(deftest a-failed-write-keeps-the-old-file ()
  (let ((path (tmp "keep.off")))
    (push path *files*)
    (write-off (skin (list (hexz 0) (hexz 1))) path)
    (let ((before (read-off path)))
      (signals file-error (write-off (skin (list (hexz 0) (hexz 1))) (format nil "~a/inside" path)))
      (signals type-error (write-off 5 path))
      (is-equal (solid-vertices before) (solid-vertices (read-off path))))))

(deftest standard-corner-cases ()
  (is-equal nil (nthcdr most-positive-fixnum '(1 2)))
  (is-equal 0 (mod most-negative-fixnum -1))
  (is-equal 0 (rem most-negative-fixnum -1))
  (signals storage-condition (make-list most-positive-fixnum))
  (signals storage-condition (make-sequence 'list most-positive-fixnum))
  ;; 2^61 + 1 elements of 8 bytes wrap around to an allocation of 8 bytes
  (signals storage-condition (make-array 2305843009213693953))
  (signals storage-condition (make-sequence 'vector 2305843009213693953))
  (signals storage-condition (make-array most-positive-fixnum))
  (signals storage-condition (make-string most-positive-fixnum))
  (is-equal 100000 (length (make-array 100000)))
  (is-equal 3 (length (make-list 3)))
  ;; more values than the limit are refused, not dropped
  (is-equal multiple-values-limit
            (length (multiple-value-list (values-list (make-list multiple-values-limit)))))
  (signals program-error (values-list (make-list (+ 1 multiple-values-limit))))
  (signals program-error (apply #'values (make-list 100000))))

;;; ---- saved models mutated token by token ----

(defun tokens-of (text)
  "The start and end of every token of TEXT (runs of characters other than blanks and parens)."
  (let ((spans nil) (start nil))
    (dotimes (i (length text))
      (let ((c (char text i)))
        (if (member c '(#\Space #\Newline #\( #\)))
            (when start (push (cons start i) spans) (setq start nil))
            (unless start (setq start i)))))
    (when start (push (cons start (length text)) spans))
    (coerce (reverse spans) 'vector)))

(defparameter *odd-tokens*
  '("-1" "0" "1" "5" "99999" "4611686018427387903" "-4611686018427387904" "1d300" "-0.0" "1/3"
    "nil" "t" ":bogus" ":x" "\"x\"" "\"\"" "()" "(1 2)" "#(1)" ":name" ":joints" ":rings"))

(defun mutate-model-text (text spans)
  (let ((out text))
    ;; mutate from the end so that earlier spans stay valid
    (dolist (k (sort (loop repeat (if (= 0 (rnd 3)) 3 1) collect (rnd (length spans))) #'>))
      (let* ((span (aref spans k)) (s (car span)) (e (cdr span)))
        (setq out (concatenate 'string (subseq out 0 s)
                               (case (rnd 4)
                                 (0 "")
                                 (1 (concatenate 'string (subseq out s e) " " (subseq out s e)))
                                 (t (pick-one *odd-tokens*)))
                               (subseq out e)))))
    out))

(deftest mutated-model-files ()
  (let* ((good (tmp "mut-good.model")) (bad (tmp "mut.model"))
         (limb (make-limb :limits '((:x -90 90)) :coefficient 0.5)))
    (push good *files*) (push bad *files*)
    (rotate-joint limb "elbow" :x 30)
    (save-model limb good)
    (let* ((text (with-open-file (s good)
                   (let ((lines nil))
                     (loop for line = (read-line s nil) while line do (push line lines))
                     (format nil "~{~a~%~}" (reverse lines)))))
           (spans (tokens-of text))
           (loaded 0) (refused 0) (other 0) (broken 0) (later 0))
      (is (> (length spans) 300))
      (dotimes (k 300)
        (with-open-file (s bad :direction :output :if-exists :supersede)
          (write-string (mutate-model-text text spans) s))
        (let ((m (handler-case (load-model bad)
                   (file-error () (incf refused) nil)
                   (error (c) (incf other)
                     (when (< other 4) (format t "load-model: not a file-error: ~a~%" c))
                     nil))))
          (when m
            (incf loaded)
            (unless (solid-whole-p m) (incf broken))
            ;; what loaded must pose, subdivide, measure and draw, or say why not
            (dolist (thunk (list (lambda () (dolist (j (solid-joints m)) (rotate-joint m j :x 45)))
                                 (lambda () (reset-pose m))
                                 (lambda () (subdivide m 1))
                                 (lambda () (solid-volume m))
                                 (lambda () (joint-region-volume m "elbow"))
                                 (lambda () (write-svg m (tmp "mut.svg")))
                                 (lambda () (render m (tmp "mut.png") :width 8 :height 8))))
              (handler-case (funcall thunk) (error () (incf later))))
            (unless (solid-whole-p m) (incf broken)))))
      (push (tmp "mut.svg") *files*) (push (tmp "mut.png") *files*)
      (format t "mutated models: ~d loaded, ~d refused, ~d later errors~%" loaded refused later)
      ;; the kernel's reader checks every index, real and the closed polyhedron, so only a
      ;; few mutations (a number changed, a duplicated point) still load; enough of them do
      ;; to drive the posing, subdividing and drawing below
      (is (> refused 100))
      (is (>= loaded 10))
      (is-equal 0 other)
      (is-equal 0 broken))))

(deftest nul-characters-in-names-and-paths ()
  ;; the C side stops at a NUL: "dir/a<NUL>b.obj" must not write "dir/a"
  (let* ((cut (tmp "nul")) (path (format nil "~a~cb.obj" cut (code-char 0))))
    (push cut *files*)
    (signals-naming type-error "PATH" (write-obj (make-limb) path))
    (signals-naming type-error "PATH" (render (make-limb) path :width 4 :height 4))
    (signals-naming type-error "PATH" (read-off path))
    (signals-naming file-error "NUL" (with-open-file (s path :direction :output) (write-string "x" s)))
    (signals-naming file-error "NUL" (probe-file path))
    (is (not (probe-file cut)))
    (signals-naming type-error "NAME" (skin (list (hexz 0) (hexz 1)) :name (format nil "a~cb" (code-char 0))))))

(deftest the-process-survives ()
  ;; everything above ran in this process; a fresh limb still measures as it did at the start
  (is-equal *rest-volume* (solid-volume (make-limb)))
  (dolist (f *files*) (when (probe-file f) (delete-file f)))
  (is (notany #'probe-file *files*)))
