;;; body.lisp -- the human figure: (make-body &key ...) builds one solid, head to feet, from
;;; plates, the way the paper designs it: the chest skinned from seven sagittal sections, its
;;; neck, abdomen and shoulder connection faces, the abdomen's deformation-control plate, arms
;;; from hexagons, legs from octagons, and null solids at the joints, whose coefficients and
;;; muscle functions come from the joint table in muscles.lisp.
;;;
;;; Numbers are centimetres in the figure's frame: x toward its right, y toward its front,
;;; z up, the origin on the floor between the feet.  They are an average man's (ANSUR II
;;; means, 175.6 cm), placed by eye on the front and side views of the rendered figure.

(require "muscles")
(require "hand")
(require "foot")

(defvar *body-scale* 1.0
  "Every coordinate of the figure is multiplied by this while MAKE-BODY builds it.")

(defun body-point (x y z)
  "A point of the figure, scaled by *BODY-SCALE*."
  (list (* *body-scale* x) (* *body-scale* y) (* *body-scale* z)))

(defun body-fatten (r n)
  "The control radius that gives a subdivided N-gon ring of radius about R: Doo-Sabin
rounds a regular N-gon to a curve through its edge midpoints, cos(pi/N) of its radius."
  (/ r (cos (/ pi n))))

(defun body-unit (v)
  (let ((len (sqrt (reduce #'+ (mapcar (lambda (a) (* a a)) v)))))
    (mapcar (lambda (a) (/ a len)) v)))

(defun body-cross (a b)
  (list (- (* (second a) (third b)) (* (third a) (second b)))
        (- (* (third a) (first b)) (* (first a) (third b)))
        (- (* (first a) (second b)) (* (second a) (first b)))))

(defun body-super (c power)
  "The superellipse's coordinate for the circle's C: sign(C) |C|^(2/POWER)."
  (if (= c 0) 0d0 (* (signum c) (expt (abs c) (/ 2d0 power)))))

(defun body-ring (n center rx ry &key (normal '(0 0 1)) control (start-angle 0) (power 2))
  "An N-gon plate whose subdivided ring has semi-axes RX and RY (along the plane's
u and v axes: x and y for a horizontal plate, y and z for one facing x) about CENTER,
a point (x y z) in figure centimetres.  POWER 2 gives an ellipse; a larger POWER a
superellipse |u/RX|^POWER + |v/RY|^POWER = 1, boxier, as a waist or hip section is.
The points run as REGULAR-PLATE's do: the first at START-ANGLE from u, counter-clockwise
seen from the side NORMAL points to."
  (if (= power 2)
      (regular-plate n (* *body-scale* (body-fatten rx n))
                     :radius-y (* *body-scale* (body-fatten ry n))
                     :center (apply #'body-point center) :normal normal
                     :control control :start-angle start-angle)
      (let* ((w (body-unit normal))
             (u (body-unit (if (> (abs (first w)) 0.9)
                               (list 0 1 0)
                               (let ((d (first w))) (list (- 1 (* d d)) (- (* d (second w))) (- (* d (third w))))))))
             (v (body-cross w u))
             (a (body-fatten rx n))
             (b (body-fatten ry n))
             (pts nil))
        (dotimes (k n)
          (let* ((th (* pi (/ (+ start-angle (/ (* 360d0 k) n)) 180)))
                 (cu (* a (body-super (cos th) power)))
                 (cv (* b (body-super (sin th) power))))
            (push (apply #'body-point (mapcar (lambda (c0 e1 e2) (+ c0 (* cu e1) (* cv e2)))
                                              center u v))
                  pts)))
        (plate (nreverse pts) :center (apply #'body-point center) :control control))))

(defun body-section (x yz &key control)
  "A sagittal section: the plate in the plane x = X through the points YZ, a list of (y z)."
  (plate (mapcar (lambda (p) (body-point x (first p) (second p))) yz) :control control))

;;; ---------------------------------------------------------------------------------------
;;; Small list helpers (the figure needs only these few)

(defun body-slice (list start end)
  "The elements of LIST from index START up to, not including, END."
  (let ((result nil) (i 0))
    (dolist (x list)
      (when (and (<= start i) (< i end)) (push x result))
      (setq i (+ i 1)))
    (nreverse result)))

(defun body-any-p (predicate list)
  "True when PREDICATE holds for some element of LIST."
  (dolist (x list nil)
    (when (funcall predicate x) (return t))))

(defun body-all-p (predicate list)
  "True when PREDICATE holds for every element of LIST."
  (dolist (x list t)
    (unless (funcall predicate x) (return nil))))

(defun body-entry (key table)
  "The element of TABLE whose first element is the symbol or string KEY, ignoring case."
  (dolist (e table nil)
    (when (string-equal (first e) key) (return e))))

;;; ---------------------------------------------------------------------------------------
;;; Picking faces by their vertices

(defun body-same-point-p (a b)
  (< (+ (abs (- (first a) (first b))) (abs (- (second a) (second b)))
        (abs (- (third a) (third b))))
     1d-6))

(defun body-faces-among (solid points)
  "Indices of SOLID's faces all of whose vertices are among POINTS."
  (let* ((inside (coerce (mapcar (lambda (v) (body-any-p (lambda (p) (body-same-point-p v p)) points))
                                 (solid-vertices solid))
                         'vector))
         (result nil)
         (i 0))
    (dolist (f (solid-faces solid))
      (when (body-all-p (lambda (k) (aref inside k)) f)
        (push i result))
      (setq i (+ i 1)))
    (nreverse result)))

(defun body-section-points (sections indices)
  "The points at positions INDICES of each plate in SECTIONS."
  (let ((result nil))
    (dolist (s sections)
      (let ((pts (plate-points s)))
        (dolist (k indices) (push (nth k pts) result))))
    result))

(defun body-merge-faces (solid sections indices name)
  "SOLID with the faces spanned by the points INDICES of SECTIONS merged into the face NAME."
  (let ((faces (body-faces-among solid (body-section-points sections indices))))
    (when (null faces)
      (error "make-body: no faces found for the connection face ~a" name))
    (connection solid faces :name name)))

;;; ---------------------------------------------------------------------------------------
;;; The trunk

;; Each chest section runs bottom-front, front, top-front, top, top-back, back, bottom-back,
;; as (x ((y z) ...)).  The top vertex is single, so the top strip of the three middle
;; sections merges into an octagon (the neck face); the bottom edge of the five middle
;; sections gives the abdomen face, a 10-gon.  The outer sections are the shoulder caps,
;; sized to the top of the upper arm (the arms are out).
(defparameter *chest-sections*
  '((0.0  ((11.0 112.0) (14.5 126.0) (7.5 143.3) (0.0 147.0) (-6.9 149.3) (-13.5 131.0) (-11.0 112.0)))
    (7.0  ((9.5 112.0) (14.6 126.5) (5.2 144.6) (0.0 146.6) (-5.2 148.2) (-13.3 131.0) (-10.8 112.0)))
    (15.0 ((5.5 112.5) (13.2 127.0) (5.5 142.3) (0.0 145.5) (-6.0 145.0) (-12.4 131.0) (-6.0 112.5)))
    (18.5 ((4.0 133.5) (6.0 139.5) (2.8 144.4) (-1.0 145.0) (-5.0 144.4) (-8.0 139.5) (-5.0 133.5))))
  "The right half of the chest's seven sagittal sections (the left half is its mirror).")

(defparameter *chest-control-x* 17.0
  "Where the chest's two control plates stand, between its last section and the shoulder cap.")

(defun chest-control-section ()
  "The right underarm section, interpolated between the two outer sections at
*CHEST-CONTROL-X*: the chest's control plate for the right shoulder, so that the
shoulder's joint region stops at the chest's x = 14 section instead of taking in the
whole trunk."
  (let* ((a (third *chest-sections*))
         (b (fourth *chest-sections*))
         (u (/ (- *chest-control-x* (first a)) (- (first b) (first a)))))
    (list *chest-control-x*
          (mapcar (lambda (p q)
                    (list (+ (first p) (* u (- (first q) (first p))))
                          (+ (second p) (* u (- (second q) (second p))))))
                  (second a) (second b)))))

(defun chest-plates ()
  "The seven sagittal heptagons, from the figure's left side to its right, with the two
control sections under the arms (nine plates)."
  (let* ((secs (append (body-slice *chest-sections* 0 3)
                       (list (append (chest-control-section) '(t)))
                       (last *chest-sections*)))
         (right (mapcar (lambda (s) (body-section (first s) (second s) :control (third s))) secs))
         (left (mapcar (lambda (s) (body-section (- (first s)) (second s) :control (third s)))
                       (reverse (rest secs)))))
    (append left right)))

(defun make-chest ()
  "The chest: seven sagittal sections (and two control sections) skinned from left to
right, the caps :start and :end the shoulder faces, and the connection faces neck (an
octagon) and abdomen (a 10-gon)."
  (let* ((plates (chest-plates))
         (chest (skin plates :name "chest"))
         (middle3 (body-slice plates 3 6))
         (middle5 (body-slice plates 2 7)))
    (setq chest (body-merge-faces chest middle3 '(2 3 4) "neck"))
    (body-merge-faces chest middle5 '(0 6) "abdomen")))

;; The pelvis: seven sagittal hexagons from the left hip to the right, each running
;; top-front, front, bottom-front, bottom-back, buttock, top-back.  Its top strip is the waist
;; face (a 14-gon with a vertex on the midline at the front and the back, like the chest's
;; abdomen face, so that abdomen, waist and pelvis pair their vertices without a twist), its
;; bottom strip two leg faces with the crotch between them.
(defparameter *pelvis-sections*
  '((0.0  ((10.5 95.0) (10.4 88.5) (7.5 85.0) (-10.5 85.0) (-14.8 88.0) (-12.9 95.0)))
    (5.0  ((10.3 95.0) (10.4 88.3) (9.0 84.5) (-12.0 84.5) (-15.1 88.0) (-12.7 95.0)))
    (11.0 ((9.6 94.8) (10.4 88.0) (10.8 83.5) (-12.8 83.5) (-15.4 88.0) (-12.1 94.8)))
    (17.4 ((5.6 93.0) (6.0 87.5) (6.8 83.0) (-10.3 83.0) (-10.5 87.5) (-7.6 93.0))))
  "The midline and right-half sections of the pelvis (the left half is their mirror).")

(defun pelvis-plates ()
  (let ((right (mapcar (lambda (s) (body-section (first s) (second s))) *pelvis-sections*))
        (left (mapcar (lambda (s) (body-section (- (first s)) (second s)))
                      (reverse (rest *pelvis-sections*)))))
    (append left right)))

(defun make-pelvis ()
  "The pelvis, skinned from its left side to its right; its caps are renamed away, its top
strip is the face \"start\" (so it can be glued below the waist) and its bottom strip gives
the faces left-leg and right-leg (three sections each) with the crotch between them."
  (let* ((plates (pelvis-plates))
         (pelvis (skin plates :name "pelvis")))
    (setq pelvis (rename-face pelvis "start" "left-side"))
    (setq pelvis (rename-face pelvis "end" "right-side"))
    (setq pelvis (body-merge-faces pelvis plates '(0 5) "start"))
    (setq pelvis (body-merge-faces pelvis (body-slice plates 0 3) '(2 3) "left-leg"))
    (body-merge-faces pelvis (body-slice plates 4 7) '(2 3) "right-leg")))

(defparameter *waist-start* (- 90 (* 3 (/ 360 14)))
  "The start angle of the abdomen's and the waist's 14-gons: a vertex straight ahead and
straight behind, none at the sides, as on the pelvis's top face and the chest's abdomen
face (resampled to 14 by glue); so every ring is its own mirror image.")

(defun make-abdomen ()
  "The abdomen: three 12-gons below the chest; the middle one (the paper's Q6) is the
deformation-control plate that keeps the waist's volume."
  (skin (list (body-ring 14 '(0 -0.3 107.0) 16.2 11.7 :power 2.7 :start-angle *waist-start*)
              (body-ring 14 '(0 -0.8 103.2) 16.7 11.9 :power 2.7 :control t
                         :start-angle *waist-start*)
              (body-ring 14 '(0 -1.2 99.6) 16.9 11.7 :power 2.7 :start-angle *waist-start*))
        :name "abdomen"))

;;; ---------------------------------------------------------------------------------------
;;; Joints

(defun make-joint (kind side plate pivot)
  "The null solid of joint KIND (a symbol of the joint table) on SIDE (:right, :left or
nil for the midline) at PLATE, turning about PIVOT (figure centimetres)."
  (null-solid plate
              :name (if side
                        (format nil "~(~a~)-~(~a~)" side kind)
                        (format nil "~(~a~)" kind))
              :pivot (apply #'body-point pivot)
              :coefficient (joint-coefficient kind)
              :axes (joint-axes kind)
              :limits (joint-limits kind (or side :right))
              :muscle (joint-muscle kind (or side :right))))

(defun body-side-name (side part)
  (format nil "~(~a~)-~a" side part))

;;; ---------------------------------------------------------------------------------------
;;; Arms (out along x: the rest pose is a T-pose, palms down)

;; Upper arm and forearm plates of the right arm as (x y z depth height control):
;; each a hexagon facing x, DEPTH its semi-axis along y, HEIGHT along z.
(defparameter *upper-arm* '((22.0 -1.0 140.5 5.9 5.8 nil) (29.0 -1.0 140.5 5.5 5.3 t)
                            (34.0 -1.0 140.5 5.3 5.0 nil) (40.0 -1.0 140.5 4.6 4.4 t)
                            (43.5 -1.2 140.5 4.1 3.9 nil)))
(defparameter *forearm* '((47.7 -1.2 140.5 4.2 4.0 nil) (51.3 -1.0 140.5 4.8 4.3 t)
                          (61.3 -0.8 140.5 3.8 3.2 nil) (67.3 -0.6 140.5 3.0 2.3 t)
                          (70.8 -0.5 140.5 2.8 2.0 nil)))
(defparameter *arm-joints*
  ;; (kind x depth height pivot): the joint ring at X with its semi-axes, and the pivot.
  ;; The joint centres are 28.4 (shoulder-elbow) and 27.1 (elbow-wrist) apart, as de Leva's
  ;; scaled to the ANSUR stature.  The shoulder's pivot lies 5.5 cm below the arm's axis and
  ;; 5 cm in front of it, so that lowering the arm swings it out and a little forward, as the
  ;; shoulder girdle carries the humerus out when the arm comes down, and the arm hangs
  ;; clear of the chest; the elbow's lies on the front of the arm, the inside of the bend.
  '((shoulder 19.5 5.9 5.7 (17.5 4.0 135.0))
    (elbow 45.6 4.1 3.9 (45.6 2.5 140.5))
    (wrist 72.7 2.8 2.0 (72.7 -0.5 140.5))))

(defun body-arm-ring (spec sign)
  (let ((x (* sign (first spec))))
    (body-ring 6 (list x (second spec) (third spec)) (fourth spec) (fifth spec)
               :normal (list sign 0 0) :control (nth 5 spec))))

(defun make-arm-chain (side)
  "The solids of one arm, shoulder to fingertips, ready to glue onto the chest."
  (let ((sign (if (eq side :right) 1 -1)))
    (flet ((joint (kind)
             (let* ((spec (body-entry kind *arm-joints*))
                    (x (* sign (second spec)))
                    (pivot (fifth spec))
                    (z (third pivot)))
               (make-joint kind side
                           ;; a null solid's plate faces along the chain, from the
                           ;; earlier solid to the later, so glue pairs its loops
                           ;; with the neighbours' without a twist
                           (body-ring 6 (list x (second pivot) z) (third spec) (fourth spec)
                                      :normal (list sign 0 0))
                           (list (* sign (first pivot)) (second pivot) z))))
           (part (specs name)
             (skin (mapcar (lambda (s) (body-arm-ring s sign)) specs)
                   :name (body-side-name side name))))
      (list (joint 'shoulder) (part *upper-arm* "upper-arm")
            (joint 'elbow) (part *forearm* "forearm")
            (joint 'wrist) (make-hand side)))))

;; The right arm of the body on a stub of shoulder, for studying the arm alone.
(defun make-arm ()
  "The body's right arm -- upper arm, forearm and hand, glued through the joints
right-shoulder, right-elbow and right-wrist -- on a short hexagonal prism, the part
shoulder-stub, standing for the chest.  It lies along +x as in the T-pose of MAKE-BODY."
  (apply #'glue
         (skin (list (body-ring 6 '(11.0 -1.0 140.5) 6.0 6.2 :normal '(1 0 0))
                     (body-ring 6 '(17.0 -1.0 140.5) 6.2 6.4 :normal '(1 0 0)))
               :name "shoulder-stub")
         (make-arm-chain :right)))

;;; ---------------------------------------------------------------------------------------
;;; Legs

;; Thigh and shank plates of the right leg as (x y z width depth control): horizontal
;; octagons, WIDTH the semi-axis along x, DEPTH along y.
(defparameter *thigh* '((9.0 -1.8 78.0 8.3 11.0 nil) (8.9 -1.6 72.5 8.4 9.8 t)
                        (8.3 -1.2 66.0 7.9 8.7 nil) (7.2 -1.0 56.0 6.4 6.6 t)
                        (6.8 -1.0 52.0 5.9 6.1 nil)))
(defparameter *shank* '((6.6 -1.2 45.3 5.6 5.7 nil) (6.6 -2.2 36.5 6.2 6.7 t)
                        (6.1 -3.4 25.0 4.6 4.9 nil) (5.4 -4.6 14.0 3.5 3.6 t)
                        (5.2 -5.0 10.5 3.4 3.7 nil)))
(defparameter *leg-joints*
  ;; (kind (x y z) width depth pivot): the ring's centre and semi-axes, the pivot.  The hip
  ;; centre is at the height of the femoral head (trochanter less 0.7 cm) and 4 cm forward,
  ;; toward the groin, the inside of a flexed hip; the knee's is on the back of the knee, the
  ;; inside of its bend; the ankle's 1.2 cm below the malleoli.  Hip-knee 42.2 and
  ;; knee-ankle 43.6 cm, the de Leva lengths within 2 %.
  '((hip (9.1 -2.0 81.0) 8.2 11.2 (8.0 4.0 89.5))
    (knee (6.7 -1.0 48.6) 5.8 5.9 (6.5 -6.2 48.6))
    (ankle (5.2 -5.0 7.8) 3.5 3.9 (5.0 -5.0 5.0))))

(defun make-leg-chain (side)
  "The solids of one leg, hip to toes, ready to glue below the pelvis."
  (let ((sign (if (eq side :right) 1 -1)))
    (flet ((joint (kind)
             (let* ((spec (body-entry kind *leg-joints*))
                    (pivot (fifth spec))
                    (c (second spec)))
               (make-joint kind side
                           (body-ring 8 (list (* sign (first c)) (second c) (third c))
                                      (third spec) (fourth spec) :normal '(0 0 -1))
                           (list (* sign (first pivot)) (second pivot) (third pivot)))))
           (part (specs name)
             (skin (mapcar (lambda (s)
                             (body-ring 8 (list (* sign (first s)) (second s) (third s))
                                        (fourth s) (fifth s) :control (nth 5 s)))
                           specs)
                   :name (body-side-name side name))))
      (list (joint 'hip) (part *thigh* "thigh")
            (joint 'knee) (part *shank* "shank")
            (joint 'ankle) (make-foot side)))))

;;; ---------------------------------------------------------------------------------------
;;; Neck and head

(defun make-neck ()
  "The neck: three octagons, tilted like the chest's neck face below and the jaw above;
the middle one is the control plate of the neck joint."
  (skin (list (body-ring 8 '(0 -0.3 148.3) 6.3 6.4 :normal '(0 0.3 1))
              (body-ring 8 '(0 -0.2 150.5) 6.2 6.3 :normal '(0 0.3 1) :control t)
              (body-ring 8 '(0 0.1 152.5) 5.8 6.1 :normal '(0 0.35 1)))
        :name "neck"))

;; Head plates from the neck to the crown, each the right half of a ring as control points
;; (x y z), from the front (x = 0) round the right side to the back (x = 0); the left half is
;; its mirror.  Ten-gons have a vertex straight ahead (for the nose) and at 54, 18, -18 and
;; -54 degrees from the front; the crown is a smaller 10-gon (so the skin between it and the
;; temples pairs vertex to vertex and stays its own mirror image).  The first ring is where
;; the neck joins, from the throat up to the nape; the second is the jaw line, from the chin
;; back and up to the angle of the jaw under the ear, so the strip between them is the
;; underside of the chin and jaw.
(defparameter *head*
  '(((0 6.4 151.5) (3.6 5.4 152.2) (5.8 2.6 154.2) (6.2 -1.5 156.6) (4.1 -4.8 157.6) (0 -6.0 157.9))
    ((0 10.0 152.6) (2.9 8.8 153.0) (5.4 5.0 155.0) (6.3 -0.9 157.3) (4.4 -5.6 158.6) (0 -6.9 158.9))
    ((0 11.1 157.8) (4.0 10.2 158.0) (6.4 4.8 158.4) (7.0 -1.7 159.2) (4.5 -6.8 160.2) (0 -8.4 160.6))
    ((0 11.0 163.0) (5.3 10.3 163.0) (7.6 5.2 163.0) (7.6 -2.2 163.0) (4.7 -7.3 163.0) (0 -9.2 163.0))
    ((0 10.6 168.0) (5.4 10.0 168.0) (7.9 4.9 168.0) (7.9 -2.4 168.0) (4.9 -7.5 168.0) (0 -9.5 168.0))
    ((0 9.0 172.5) (4.4 7.6 172.5) (7.0 3.3 172.5) (7.0 -2.1 172.5) (4.4 -6.6 172.5) (0 -8.1 172.5))
    ((0 5.4 175.8) (2.6 4.7 175.8) (4.1 2.3 175.8) (4.1 -1.4 175.8) (2.6 -3.8 175.8) (0 -4.6 175.8))))

(defun body-head-ring (half)
  "The plate through the right half-ring HALF and its mirror image."
  (let ((right (body-slice half 1 (- (length half) 1))))
    (plate (mapcar (lambda (p) (apply #'body-point p))
                   (append (list (first half)) right (last half)
                           (reverse (mapcar (lambda (p) (list (- (first p)) (second p) (third p)))
                                            right)))))))

(defun make-head ()
  "The head, skinned through the rings of *HEAD*."
  (skin (mapcar #'body-head-ring *head*) :name "head"))

;; The paper fixes odd faces by picking a vertex on the display and moving it: so are the
;; nose and the brow made, on the head's rings.  Each touch is (near (dx dy dz)): the
;; control vertex nearest NEAR (figure centimetres) moves by (dx dy dz).
(defparameter *touches*
  '(((0 11.0 163.0) (0 2.2 -0.9))       ; the nose, at the eye ring's front vertex
    ((0 11.3 158.5) (0 0.5 0))          ; the upper lip under it
    ((0 10.6 168.0) (0 0.3 0))))        ; the brow

(defun body-touch-up (body)
  "BODY with the vertices of *TOUCHES* moved (scaled by *BODY-SCALE*)."
  (dolist (tch *touches* body)
    (let ((d (second tch)))
      (move-vertex body (nearest-vertex body (apply #'body-point (first tch)))
                   (* *body-scale* (first d)) (* *body-scale* (second d))
                   (* *body-scale* (third d))))))

;;; ---------------------------------------------------------------------------------------

(defun make-waist-joint ()
  "The waist's null solid, between the abdomen and the pelvis (its plate faces down, the
way the chain runs)."
  (make-joint 'waist nil (body-ring 14 '(0 -1.4 97.0) 17.0 11.6 :normal '(0 0 -1) :power 2.7
                         :start-angle *waist-start*)
              '(0 -4.0 97.5)))

(defun make-neck-joint ()
  "The neck's null solid, between the neck and the head, tilted like the jaw.  Its pivot
is on the neck's axis halfway up the neck, below the joint ring, so the head turns as if
the neck bent along its length: a nod of 40 degrees brings the chin down over the throat
and looking up 40 tips it back over the nape, neither passing into the neck."
  (make-joint 'neck nil (body-ring 8 '(0 0.3 154.4) 5.95 6.2 :normal '(0 0.4 1))
              '(0 0 150.0)))

(defun make-trunk ()
  "The trunk alone: chest, abdomen, waist joint and pelvis glued, the neck, shoulder and
leg faces left closed.  (The paper's trunk polyhedron.)"
  (glue (make-chest) (make-abdomen) (make-waist-joint) (make-pelvis) :at "abdomen"))

(defun make-body (&key (height 175.6))
  "Build the whole figure as one solid, standing with its ARMS OUT (a T-pose, palms down):
head, neck, chest, abdomen, pelvis, upper arms, forearms, hands, thighs, shanks and feet,
glued through the joints neck, waist, right-/left-shoulder, -elbow, -wrist, -hip, -knee
and -ankle (coefficients, axes, limits and muscle functions from *joint-table* in
muscles.lisp).  HEIGHT (cm, default 175.6) scales the whole figure.

The rest pose has the arms along x, so lowering the right arm to the side is +80 about y
and the left arm's -80; a right elbow flexes forward with +z (upward with -y), a left with
-z (+y); knees bend with negative x, hips lift the thigh forward with positive x, the head
nods forward with negative x.  The joint tree runs from the chest: arms from the shoulders,
the head from the neck joint, and pelvis and legs from the waist."
  (unless (and (realp height) (< 50 height 300))
    (error "make-body: HEIGHT must be a stature in centimetres between 50 and 300, got ~s"
           height))
  (let* ((*body-scale* (/ height 175.6))
         (body (make-chest)))
    (setq body (apply #'glue body (make-arm-chain :right)))
    (setq body (apply #'glue body (append (make-arm-chain :left) (list :at "start"))))
    ;; the neck is glued straight onto the chest and the joint is above it: parts glued
    ;; without a null solid between them do not follow each other's joints
    (setq body (glue body (make-neck) (make-neck-joint) (make-head) :at "neck"))
    (setq body (glue body (make-abdomen) (make-waist-joint) (make-pelvis) :at "abdomen"))
    (setq body (apply #'glue body (append (make-leg-chain :right) (list :at "right-leg"))))
    (body-touch-up (apply #'glue body (append (make-leg-chain :left) (list :at "left-leg"))))))

;;; ---------------------------------------------------------------------------------------

(defparameter *everyday-poses*
  '(("rest" ())
    ("arms at the sides" (("right-shoulder" :y 85) ("left-shoulder" :y -85)))
    ("sitting" (("right-hip" :x 90) ("left-hip" :x 90) ("right-knee" :x -90) ("left-knee" :x -90)
                ("right-shoulder" :y 80) ("left-shoulder" :y -80)
                ("right-elbow" :z 50) ("left-elbow" :z -50)))
    ("walking" (("right-hip" :x 25) ("right-knee" :x -15) ("left-hip" :x -12) ("left-knee" :x -35)
                ("right-shoulder" :y 80) ("left-shoulder" :y -80)
                ("right-elbow" :z 20) ("left-elbow" :z -20)))
    ("reaching up" (("right-shoulder" :y -80) ("left-shoulder" :y 80)))
    ("arms forward" (("right-shoulder" :z 90) ("left-shoulder" :z -90)))
    ("squat" (("right-hip" :x 110) ("left-hip" :x 110) ("right-knee" :x -120) ("left-knee" :x -120)
              ("right-ankle" :x 20) ("left-ankle" :x 20)))
    ("nod" (("neck" :x -40)))
    ("look up" (("neck" :x 40)))
    ("elbows flexed" (("right-shoulder" :y 85) ("left-shoulder" :y -85)
                      ("right-elbow" :z 120) ("left-elbow" :z -120))))
  "The ten everyday poses, as (name pose-list) with MAKE-BODY's joint names and angles
(positive on the right, mirrored on the left): each is a list POSE takes.")
