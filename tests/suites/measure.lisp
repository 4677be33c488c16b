;;; Measuring the surface: self-crossings (pairs of triangles passing through each other),
;;; section-girth and section-extent (the tape measure), joint-pivot; and bad arguments.

(require "body")

(defun rect-plate (z a b &key control)
  "The rectangle a (along x) by b (along y) centred on the z axis at height Z."
  (let ((x (/ a 2.0)) (y (/ b 2.0)))
    (plate (list (list (- x) (- y) z) (list x (- y) z) (list x y z) (list (- x) y z))
           :control control)))

(defun hexz (z &key control (r 1.0))
  (regular-plate 6 r :center (list 0 0 z) :control control))

(defun make-bar ()
  "A box 6 by 4 by 10 skinned through three rectangles."
  (skin (list (rect-plate 0 6 4) (rect-plate 5 6 4) (rect-plate 10 6 4))))

(defun make-jointed ()
  "Two hexagonal tubes joined at an elbow that bends about y, with no limits."
  (glue (skin (list (hexz 0) (hexz 4 :control t) (hexz 8)) :name "upper")
        (null-solid (hexz 10) :name "elbow" :pivot '(0 0 10))
        (skin (list (hexz 12) (hexz 16 :control t) (hexz 20)) :name "fore")))

(deftest closed-solids-do-not-cross-themselves ()
  (let ((bar (make-bar)) (arm (make-jointed)))
    (is-equal 0 (self-crossings bar))
    (is-equal 0 (self-crossings bar :level 2))
    (is-equal nil (self-crossings bar :level 1 :list t))
    (is-equal 0 (self-crossings arm :level 2))
    (rotate-joint arm "elbow" :y 60)
    (is-equal 0 (self-crossings arm :level 2))))

(deftest a-folded-elbow-crosses-itself ()
  ;; bent by 175 degrees the forearm lies back along the upper arm, through it
  (let ((arm (make-jointed)))
    (rotate-joint arm "elbow" :y 175)
    (let ((n (self-crossings arm :level 1))
          (pairs (self-crossings arm :level 1 :list t))
          (faces (solid-face-count (subdivide arm 1))))
      (is (> n 0))
      (is (consp pairs))
      (is (<= (length pairs) n))
      (is (every (lambda (p) (and (= (length p) 2) (< -1 (first p) (second p) faces))) pairs))
      ;; ascending by the first face, then the second
      (is (loop for (a b) on pairs
                while b
                always (or (< (first a) (first b))
                           (and (= (first a) (first b)) (< (second a) (second b)))))))
    ;; by parts: the forearm through the upper arm (and the bands at the elbow)
    (let ((parts (crossing-parts arm :level 1)))
      (is (consp parts))
      (is-equal (self-crossings arm :level 1) (reduce #'+ (mapcar #'third parts)))
      (is (every (lambda (r) (and (member (first r) '("upper" "fore") :test #'string=)
                                  (member (second r) '("upper" "fore") :test #'string=)))
                 parts))
      (is (assoc "upper" parts :test #'string=))
      ;; most crossings first
      (is (apply #'>= (mapcar #'third parts))))
    (reset-pose arm)
    (is-equal 0 (self-crossings arm :level 1))
    (is-equal nil (crossing-parts arm :level 1))))

(deftest a-tube-turning-back-through-itself ()
  ;; up from z 0 to 10, then back down wider to z 5: the end face cuts the narrow tube
  (let ((s (skin (list (hexz 0) (hexz 10) (hexz 5 :r 2.0)))))
    (is (> (self-crossings s) 0))
    ;; every listed pair has the end face (the wide cap) or a face of the wide band in it
    (is (> (length (self-crossings s :list t)) 0))))

(deftest girth-of-a-box-is-twice-its-sides ()
  (let ((bar (make-bar)))
    (is-near 20.0 (section-girth bar 2.5 :level 0) 1d-12)
    (is-near 20.0 (section-girth bar 7.5 :level 0) 1d-12)
    (is-near 6.0 (first (section-extent bar 2.5 :level 0)) 1d-12)
    (is-near 4.0 (second (section-extent bar 2.5 :level 0)) 1d-12)
    ;; a plane x = 0 cuts the 4 x 10 side: 2 (4 + 10)
    (is-near 28.0 (section-girth bar 0 :level 0 :axis :x) 1d-12)
    (is-near 4.0 (first (section-extent bar 0 :level 0 :axis :x)) 1d-12)
    (is-near 10.0 (second (section-extent bar 0 :level 0 :axis :x)) 1d-12)
    ;; the subdivided box is rounder and smaller, never larger
    (let ((g (section-girth bar 5)))
      (is (< 16.0 g 20.0)))
    (is-equal 0.0 (section-girth bar 11 :level 0))
    (is-equal '(0.0 0.0) (section-extent bar -1))))

(deftest girth-of-a-round-tube-is-near-two-pi-r ()
  (let ((tube (skin (list (regular-plate 64 5.0 :center '(0 0 0))
                          (regular-plate 64 5.0 :center '(0 0 20))))))
    (is-near (* 2 64 5 (sin (/ pi 64))) (section-girth tube 10 :level 0) 1d-9)
    (is-near (* 2 pi 5) (section-girth tube 10 :level 2) (* 2 pi 5 2d-3))))

(deftest girth-of-one-part ()
  (let ((arm (make-jointed)))
    ;; at rest the upper arm runs from z 0 to 8, the forearm from 12 to 20, both radius 1
    (is-near 6.0 (section-girth arm 4 :level 0) 1d-12)
    (is-near 6.0 (section-girth arm 4 :level 0 :part "upper") 1d-12)
    (is-near 6.0 (section-girth arm 4 :level 0 :part '("upper" "fore")) 1d-12)
    (is-equal 0.0 (section-girth arm 4 :level 0 :part "fore"))
    (is-near 6.0 (section-girth arm 16 :level 0 :part 'fore) 1d-12)
    (is-equal 0.0 (section-girth arm 16 :level 0 :part "UPPER"))
    ;; a plane along the arm: the forearm's section (with the elbow's ring at z 10, whose
    ;; vertices count as the child part's) is shorter than the whole one
    (let ((whole (section-extent arm 0.5 :axis :x :level 0))
          (fore (section-extent arm 0.5 :axis :x :level 0 :part "fore")))
      (is-near 20.0 (second whole) 1d-12)
      (is-near 10.0 (second fore) 1d-12))))

(deftest joint-pivot-follows-the-parent ()
  (let ((arm (make-jointed)))
    (is-equal '(0.0 0.0 10.0) (mapcar (lambda (x) (float x 1d0)) (joint-pivot arm "elbow")))
    ;; the elbow's own angle does not move its pivot
    (rotate-joint arm "elbow" :y 90)
    (let ((p (joint-pivot arm "ELBOW")))
      (is-near 0.0 (first p) 1d-12)
      (is-near 10.0 (third p) 1d-12))))

(deftest body-pivots-and-measures ()
  (let ((b (make-body)))
    (let ((hip (joint-pivot b "right-hip")) (knee (joint-pivot b "right-knee")))
      ;; bending the hip carries the knee's pivot about the hip's pivot: distance kept
      (let ((d0 (sqrt (reduce #'+ (mapcar (lambda (a c) (expt (- a c) 2)) hip knee)))))
        (pose b '(("right-hip" :x 90)))
        (let ((k (joint-pivot b "right-knee")) (h (joint-pivot b "right-hip")))
          (is-near d0 (sqrt (reduce #'+ (mapcar (lambda (a c) (expt (- a c) 2)) h k))) 1d-9)
          ;; +90 about x takes the rest offset (0 dy dz) to (0 -dz dy)
          (is-near (+ (third hip) (- (second knee) (second hip))) (third k) 1d-9)
          (is (> (second k) (second hip))))))
    (reset-pose b)
    ;; one thigh alone is smaller than the section through both
    (let* ((z (- (third (joint-pivot b "right-knee")) -20))
           (both (section-girth b z))
           (right (section-girth b z :part "right-thigh"))
           (left (section-girth b z :part "left-thigh")))
      (is (> right 20))
      (is (< right both))
      (is-near right left 1d-6))))

(deftest measure-bad-arguments ()
  (let ((bar (make-bar)) (arm (make-jointed)))
    (signals type-error (self-crossings 3))
    (signals type-error (self-crossings bar :level -1))
    (signals type-error (self-crossings bar :level 'two))
    (signals program-error (self-crossings bar :depth 2))
    (signals type-error (crossing-parts "bar"))
    (signals type-error (crossing-parts bar :level -2))
    (signals type-error (section-girth bar "z"))
    (signals type-error (section-girth bar 1 :axis :w))
    (signals geometry-error (section-girth arm 1 :part "hand"))
    (signals type-error (section-girth arm 1 :part '("fore" 3)))
    (signals type-error (section-extent 'bar 1))
    (signals geometry-error (joint-pivot arm "knee"))
    (signals type-error (joint-pivot arm 2.5))
    (signals type-error (joint-pivot "arm" "elbow"))
    (let ((*max-faces* 100))
      (signals storage-condition (self-crossings bar :level 3))
      (signals storage-condition (section-girth bar 2)))))
