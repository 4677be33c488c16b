;;; body.lisp -- the human figure: (make-body &key ...) builds one solid, head to feet, from
;;; plates, the way the paper designs it: the chest skinned from seven sagittal sections, its
;;; neck, abdomen and shoulder connection faces, the abdomen's deformation-control plate, arms
;;; from hexagons, legs from octagons, and null solids at the joints, whose coefficients and
;;; muscle functions come from the joint table in muscles.lisp.
;;;
;;; Numbers are centimetres in the figure's frame: x toward its right, y toward its front,
;;; z up, the origin on the floor between the feet.  They are an average man's (ANSUR II
;;; means, 175.6 cm), placed by eye on the front and side views of the rendered figure; a
;;; woman, or a figure of another mass, is his tables mapped point by point (*BODY-SEXES*,
;;; BODY-MORPH-POINT), so every figure has the same parts, joints and face names.

(require "muscles")
(require "hand")
(require "foot")

(defvar *body-scale* 1.0
  "The figure's length scale while MAKE-BODY builds it: its stature over the average man's
175.6 cm (the tables below are his).  Every coordinate of the average man's figure is
multiplied by it.")

(defvar *body-girth-scale* 1.0
  "The figure's girth scale while MAKE-BODY builds it: the factor on the average man's
breadths and girths of the hands and feet (it includes *BODY-SCALE*; 1 for him, about 0.87
for the average woman, more for a heavy figure).")

(defvar *body-morph* nil
  "While MAKE-BODY builds any figure but the average man (at any height), the map from his
tables to the figure (see BODY-MORPH-POINT); nil builds him, scaled by *BODY-SCALE*.")

(defvar *body-part* nil
  "The zone of the figure being built (:trunk, :neck, :head, :arm or :leg), which chooses
the morph's factors; nil chooses it from the coordinates.")

(defun body-point (x y z)
  "A point of the figure, given in the average man's table coordinates: scaled by
*BODY-SCALE*, or mapped by *BODY-MORPH*."
  (if *body-morph*
      (body-morph-point x y z)
      (list (* *body-scale* x) (* *body-scale* y) (* *body-scale* z))))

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
  (let* ((w (body-unit normal))
         (u (body-unit (if (> (abs (first w)) 0.9)
                           (list 0 1 0)
                           (let ((d (first w))) (list (- 1 (* d d)) (- (* d (second w))) (- (* d (third w))))))))
         (v (body-cross w u)))
    (cond ((and (= power 2) (null *body-morph*))
           (regular-plate n (* *body-scale* (body-fatten rx n))
                          :radius-y (* *body-scale* (body-fatten ry n))
                          :center (apply #'body-point center) :normal normal
                          :control control :start-angle start-angle))
          ((= power 2)
           ;; a morphed ellipse: its centre mapped, its semi-axes stretched as the map
           ;; stretches the directions u and v there
           (let ((j (body-morph-stretch center)))
             (regular-plate n (* (body-stretch-along j u) (body-fatten rx n))
                            :radius-y (* (body-stretch-along j v) (body-fatten ry n))
                            :center (apply #'body-point center) :normal normal
                            :control control :start-angle start-angle)))
          (t
           (let ((a (body-fatten rx n))
                 (b (body-fatten ry n))
                 (j (and *body-morph* (body-morph-stretch center)))
                 (pts nil))
             (dotimes (k n)
               (let* ((th (* pi (/ (+ start-angle (/ (* 360d0 k) n)) 180)))
                      (cu (* a (body-super (cos th) power)))
                      (cv (* b (body-super (sin th) power))))
                 (push (if j
                           (mapcar (lambda (c0 s e1 e2) (+ c0 (* s (+ (* cu e1) (* cv e2)))))
                                   (apply #'body-point center) j u v)
                           (apply #'body-point (mapcar (lambda (c0 e1 e2) (+ c0 (* cu e1) (* cv e2)))
                                                       center u v)))
                       pts)))
             (plate (nreverse pts) :center (apply #'body-point center) :control control))))))

(defun body-section (x yz &key control)
  "A sagittal section: the plate in the plane x = X through the points YZ, a list of (y z)."
  (plate (mapcar (lambda (p) (body-point x (first p) (second p))) yz) :control control))

;;; ---------------------------------------------------------------------------------------
;;; Connection faces: a strip of a skinned part merged into one face

(defun body-merge-faces (solid part first last from to name)
  "SOLID with the faces of PART between its rings FIRST and LAST, at the positions FROM to
TO of each ring (FACES-BETWEEN-RINGS), merged into the connection face NAME."
  (connection solid (faces-between-rings solid part first last :from from :to to) :name name))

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
  (let* ((secs (append (subseq *chest-sections* 0 3)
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
  ;; the neck: the top strip (points 2 to 4) of the middle three plates; the abdomen: the
  ;; bottom strip (the last point and the first) of the middle five
  (let ((chest (skin (chest-plates) :name "chest")))
    (setq chest (body-merge-faces chest "chest" 3 5 2 4 "neck"))
    (body-merge-faces chest "chest" 2 6 -1 0 "abdomen")))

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
    ;; the top strip (the last point and the first) of all seven plates, and the bottom
    ;; strips (points 2 and 3) of the three plates of each side
    (setq pelvis (body-merge-faces pelvis "pelvis" 0 6 -1 0 "start"))
    (setq pelvis (body-merge-faces pelvis "pelvis" 0 2 2 3 "left-leg"))
    (body-merge-faces pelvis "pelvis" 4 6 2 3 "right-leg")))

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
nil for the midline) at PLATE, turning about PIVOT (figure centimetres).  The muscle
functions give their lengths in the average man's centimetres: the joint's muscle scale is
the figure's *BODY-SCALE*, so a figure of any height bends as he does."
  (null-solid plate
              :name (if side
                        (format nil "~(~a~)-~(~a~)" side kind)
                        (format nil "~(~a~)" kind))
              :pivot (apply #'body-point pivot)
              :coefficient (joint-coefficient kind)
              :axes (joint-axes kind)
              :limits (joint-limits kind (or side :right))
              :muscle (joint-muscle kind (or side :right))
              :muscle-scale *body-scale*))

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
             (let* ((spec (assoc kind *arm-joints*))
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
             (let* ((spec (assoc kind *leg-joints*))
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

;; The head, with its face and ears, is lisp/face.lisp: MAKE-HEAD, *HEAD* and BODY-HEAD-RING.
(require "face")

;; The paper fixes odd faces by picking a vertex on the display and moving it.  Each touch
;; is (near (dx dy dz)): the control vertex nearest NEAR (figure centimetres) moves by
;; (dx dy dz).  The face's own moved vertices are made with the head (*FACE-TOUCHES*).
(defparameter *touches* '())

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

;;; ---------------------------------------------------------------------------------------
;;; Women and men of any size: the morph from the average man's tables

;; A figure is the average man's, mapped point by point.  Heights follow landmark heights
;; (piecewise linear in z); across the body each zone scales x and y by factors that may
;; change with the height (the trunk, the legs) or along the arm (the arm, out along x in
;; the T-pose, scales its length segment by segment and its girth about its axis).  A
;; chest or pelvis section lies in a plane x = const, so the trunk's x factor is constant
;; over the chest (above 110) and over the pelvis (below 96), and the sections stay planar.
;; Mass scales girths: zone factors are multiplied by G^W, G the figure's girth factor and W
;; the zone's weight (fat goes to the belly more than to the head or the hands).

(defparameter *body-sexes*
  '((:male
     :stature 175.6 :mass 85.5
     :z ((0 0) (175.6 175.6))
     ;; (z x y): trunk factors by height
     :trunk ((83 1 1) (175.6 1 1))
     :neck (1 1) :head (1 1) :shoulder 1
     ;; (|x| length-factor girth-factor): the arm out along x, from the shoulder joint's ring
     :arm ((19.5 1 1) (45.6 1 1) (72.7 1 1) (95 1 1))
     ;; (z x y girth-x girth-y): the legs' positions and girths by height
     :leg ((0 1 1 1 1) (84 1 1 1 1)))
    (:female
     :stature 162.8 :mass 67.8
     ;; landmark heights, man -> woman: malleolus, knee centre, crotch, hip centre, navel,
     ;; nipple / bustpoint, shoulder centre, acromion, chin, vertex (ANSUR II means)
     :z ((0 0) (7.3 6.3) (48.8 46.2) (84.6 78.2) (89.4 83.8) (105.7 98.0) (129.1 117.2)
         (139.5 129.2) (144.1 133.5) (152.0 140.6) (175.6 162.8))
     ;; her hips as broad as his (35.4 / 34.6), her waist (30.0 x 21.3) and chest narrower
     :trunk ((83 1.02 0.94) (96 1.02 0.94) (105.7 0.91 0.89) (110 0.85 0.93) (175.6 0.85 0.93))
     ;; neck girth 33.0 / 39.8; head breadth 14.8 / 15.4 and length 19.0 / 20.0
     :neck (0.84 0.84) :head (0.96 0.95)
     ;; where her arms leave the chest: biacromial breadth 36.5 / 41.6, and room for the arms
     ;; to hang clear of the chest
     :shoulder 0.9
     ;; the breasts: (forward z-centre z-half-height x-centre x-half-breadth), table cm
     :bust (2.2 127 10 8 9)
     ;; upper arm 31.1 / 33.5 (acromion-radiale), forearm 24.1 / 26.8, hand 18.1 / 19.3 long;
     ;; girths: biceps 30.6 / 35.8, forearm 26.4 / 31.0, wrist 15.5 / 17.6, hand 7.8 / 8.8 broad
     :arm ((19.5 0.928 0.86) (45.6 0.899 0.86) (72.7 0.938 0.88) (95 0.938 0.886))
     ;; thigh girth 61.6 / 62.5, knees together at 5.6 / 5.9, calf 37.3 / 39.2, ankle 21.6 /
     ;; 22.9, foot length 24.6 / 27.1 and breadth 9.3 / 10.2
     :leg ((0 0.92 0.908 0.91 0.908) (6 0.92 0.908 0.91 0.908) (10 0.92 0.95 0.943 0.943)
           (36 0.93 1 0.952 0.952) (48.6 0.95 1 0.95 0.95) (66 0.98 1 0.97 0.97)
           (84 1 1 0.986 0.986))))
  "The two sexes MAKE-BODY builds, as (sex :stature cm :mass kg :z :trunk :neck :head :arm
:leg): mean stature and mass (ANSUR II), and the morph from the average man's tables.")

(defparameter *body-mass-weights*
  '(:trunk ((83 0.8) (96 0.8) (105.7 1.35) (110 1.0) (175.6 1.0))
    :neck 0.4 :head 0.06
    :arm ((19.5 0.6) (45.6 0.6) (72.7 0.3) (95 0.25))
    ;; the legs' x positions and girths; their y positions keep (the foot its length); the
    ;; calves fill out with the mass (a heavy figure's calves are within about 5 % of the
    ;; mean's girth scaled by the root of the mass ratio), the knee little, so a heavy figure
    ;; can squat without the calf passing into the thigh
    :leg ((0 0.2) (25 0.5) (36 0.6) (44 0.3) (48.6 0.1) (66 0.8) (84 0.9)))
  "How much each zone's girth follows the figure's mass, as exponents of its girth factor:
the belly most, the head and the hands least.")

(defparameter *body-density* 1.07
  "The density of the figure, kg per litre (the body's mean density, lungs included): MAKE-BODY
gives a figure of MASS kg a volume of MASS / *BODY-DENSITY* litres.")

(defparameter *body-mass-volumes*
  '((0.488 0.6) (0.599 0.7) (0.659 0.75) (0.787 0.85) (0.926 0.95) (1 1) (1.078 1.05)
    (1.244 1.15) (1.422 1.25) (1.612 1.35) (1.920 1.5) (2.374 1.7))
  "The figure's volume over its sex's mean figure's (at the same height) against its girth
factor G, as (volume-ratio G), measured on the level-2 surface of both sexes (they differ by
less than 0.5 %): MAKE-BODY takes G for the mass ratio from it.")

(defun body-sex-entry (sex key)
  (getf (rest (assoc sex *body-sexes*)) key))

(defun body-interpolate (knots at)
  "The values of KNOTS, a list of (key value ...) sorted by key, interpolated linearly at
AT and held constant beyond the first and the last."
  (let ((prev (first knots)))
    (cond ((<= at (first prev)) (rest prev))
          (t (dolist (k (rest knots) (rest prev))
               (when (<= at (first k))
                 (let ((u (/ (- at (first prev)) (- (first k) (first prev)))))
                   (return (mapcar (lambda (a b) (+ a (* u (- b a)))) (rest prev) (rest k)))))
               (setq prev k))))))

(defun body-morph-z (z)
  "The figure's height (before *BODY-SCALE*) of the man's table height Z."
  (first (body-interpolate (getf *body-morph* :z) z)))

(defun body-morph-dz (z)
  "The slope of BODY-MORPH-Z at Z."
  (let ((knots (getf *body-morph* :z)))
    (if (and (rest knots) (> z (first (first (last knots)))))
        1
        (let ((prev (first knots)))
          (dolist (k (rest knots) 1)
            (when (< z (first k))
              (return (/ (- (second k) (second prev)) (- (first k) (first prev)))))
            (setq prev k))))))

(defun body-zone (x y z)
  "The zone of the man's table point (X Y Z) when *BODY-PART* does not say it."
  (declare (ignore y))
  (cond (*body-part*)
        ((and (> (abs x) 19.5) (> z 120)) :arm)
        ((> z 152.5) :head)
        ((< z 82) :leg)
        (t :trunk)))

(defun body-zone-factors (zone z)
  "(x-position y-position x-girth y-girth) factors of ZONE (not :arm) at table height Z,
the mass's share included."
  (let* ((g (getf *body-morph* :girth))
         (weights (getf *body-morph* :weights)))
    (flet ((mass (w) (expt g w)))
      (case zone
        (:leg (let ((f (body-interpolate (getf *body-morph* :leg) z))
                    (m (mass (first (body-interpolate (getf weights :leg) z)))))
                (list (* m (first f)) (second f) (* m (third f)) (* m (fourth f)))))
        ((:neck :head) (let ((f (getf *body-morph* zone))
                             (m (mass (getf weights zone))))
                         (list (* m (first f)) (* m (second f)) (* m (first f)) (* m (second f)))))
        (t (let ((f (body-interpolate (getf *body-morph* :trunk) z))
                 (m (mass (first (body-interpolate (getf weights :trunk) z)))))
             (list (* m (first f)) (* m (second f)) (* m (first f)) (* m (second f)))))))))

(defparameter *body-arm-axis* '(-1.0 140.5)
  "The (y z) of the arm's axis in the man's tables (the T-pose).")

(defparameter *body-shoulder-mass-weight* 1.0
  "The mass weight of the shoulders' breadth, where the arms leave the chest: the deltoids
widen with the mass, and the arms hanging at the sides must clear the flanks; a slimmer
figure keeps more of its bony breadth (half the weight).")

(defun body-arm-shoulder-factor ()
  "The x factor where the arm leaves the shoulder: the sex's :shoulder factor, and
*BODY-SHOULDER-MASS-WEIGHT* for the mass."
  (let ((g (getf *body-morph* :girth)))
    (* (getf *body-morph* :shoulder)
       (expt g (if (< g 1) (/ *body-shoulder-mass-weight* 2) *body-shoulder-mass-weight*)))))

(defun body-arm-x (ax)
  "The figure's distance from the midline (before *BODY-SCALE*) of the arm's table point at
distance AX: the shoulder scaled as the chest, then each segment by its length factor."
  (let* ((knots (getf *body-morph* :arm))
         (x0 (first (first knots)))
         (out (* (body-arm-shoulder-factor) (min ax x0)))
         (prev (first knots)))
    (dolist (k (rest knots) (+ out (* (second prev) (max 0 (- ax (first prev))))))
      (when (<= ax (first k))
        (return (+ out (* (second prev) (max 0 (- ax (first prev)))))))
      (setq out (+ out (* (second prev) (- (first k) (first prev)))) prev k))))

(defun body-arm-girth-at (ax)
  "The arm's girth factor at table distance AX from the midline, the mass's share included."
  (let ((knots (getf *body-morph* :arm)))
    (* (first (body-interpolate (mapcar (lambda (k) (list (first k) (third k))) knots) ax))
       (expt (getf *body-morph* :girth)
             (first (body-interpolate (getf (getf *body-morph* :weights) :arm) ax))))))

(defun body-morph-point (x y z)
  "The figure's point for the man's table point (X Y Z), by *BODY-MORPH*."
  (let ((s (getf *body-morph* :scale)))
    (if (eq (body-zone x y z) :arm)
        (let* ((ax (abs x))
               (g (body-arm-girth-at ax))
               (yc (first *body-arm-axis*))
               (zc (second *body-arm-axis*)))
          (list (* s (if (< x 0) -1 1) (body-arm-x ax))
                (* s (+ yc (* g (- y yc))))
                (* s (+ (body-morph-z zc) (* g (- z zc))))))
        (let* ((zone (body-zone x y z))
               (f (body-zone-factors zone z)))
          (list (* s (first f) x)
                (* s (+ (* (second f) y) (if (eq zone :trunk) (body-bust x y z) 0)))
                (* s (body-morph-z z)))))))

(defun body-bust (x y z)
  "How far forward the morph's :bust carries the front of the chest at the table point
(X Y Z): nothing behind the midline plane y = 0, the most at the bust's centre, falling off
as a parabola in height and in breadth; it grows with the girth factor to the power 1.5, so
a heavy woman's breasts stand further out than the mean woman's and a light one's less."
  (let ((b (getf *body-morph* :bust)))
    (if (or (null b) (<= y 0))
        0
        (destructuring-bind (dy zc hz xc hx) b
          (* dy (max 0 (- 1 (expt (/ (- z zc) hz) 2)))
             (max 0 (- 1 (expt (/ (- (abs x) xc) hx) 2)))
             (expt (getf *body-morph* :girth) 1.5))))))

(defun body-morph-stretch (center)
  "How the morph stretches the directions x, y and z about the table point CENTER, as a
list of three factors (*BODY-SCALE* included): a ring about CENTER gets its semi-axes so."
  (let* ((s (getf *body-morph* :scale)) (x (first center)) (y (second center)) (z (third center)))
    (if (eq (body-zone x y z) :arm)
        (let ((g (body-arm-girth-at (abs x))))
          (list s (* s g) (* s g)))
        (let ((f (body-zone-factors (body-zone x y z) z)))
          (list (* s (third f)) (* s (fourth f)) (* s (body-morph-dz z)))))))

(defun body-stretch-along (j e)
  "The length of the unit vector E stretched by the axis factors J."
  (sqrt (reduce #'+ (mapcar (lambda (a b) (* a a b b)) j e))))

(defun body-check-arguments (sex height mass)
  "Signal an error naming MAKE-BODY and the argument unless SEX, HEIGHT and MASS make a
person: SEX :male or :female, HEIGHT from 50 to 300 cm, MASS positive with a body-mass index
(kg / m^2 at the height) from 15 to 50."
  (unless (assoc sex *body-sexes*)
    (error "MAKE-BODY: SEX must be :male or :female, got ~s" sex))
  (unless (or (null height) (and (realp height) (< 50 height 300)))
    (error "MAKE-BODY: HEIGHT must be a stature in centimetres between 50 and 300, got ~s"
           height))
  (when mass
    (unless (and (realp mass) (> mass 0))
      (error "MAKE-BODY: MASS must be a positive mass in kilograms, got ~s" mass))
    (let* ((h (/ (or height (body-sex-entry sex :stature)) 100))
           (bmi (/ mass (* h h))))
      (unless (<= 15 bmi 50)
        (error "MAKE-BODY: MASS ~s kg at ~,1f cm is no person's (body-mass index ~,1f, outside 15 to 50)"
               mass (* 100 h) bmi)))))

(defun body-morph-for (sex height mass)
  "The morph of the figure of SEX, HEIGHT and MASS: nil for the average man at any height
with his mass scaled with it."
  (let* ((stature (body-sex-entry sex :stature))
         (k (/ height stature))
         (ratio (if mass (/ mass (* (body-sex-entry sex :mass) k k k)) 1))
         (g (first (body-interpolate *body-mass-volumes* ratio))))
    (if (and (eq sex :male) (= ratio 1))
        nil
        (list :z (body-sex-entry sex :z) :trunk (body-sex-entry sex :trunk)
              :neck (body-sex-entry sex :neck) :head (body-sex-entry sex :head)
              :shoulder (body-sex-entry sex :shoulder) :bust (body-sex-entry sex :bust)
              :arm (body-sex-entry sex :arm) :leg (body-sex-entry sex :leg)
              :girth g :weights *body-mass-weights* :scale k))))

(defun make-body (&key (sex :male) height mass)
  "Build the whole figure as one solid, standing with its ARMS OUT (a T-pose, palms down):
head, neck, chest, abdomen, pelvis, upper arms, forearms, hands, thighs, shanks and feet,
glued through the joints neck, waist, right-/left-shoulder, -elbow, -wrist, -hip, -knee
and -ankle (coefficients, axes, limits and muscle functions from *joint-table* in
muscles.lisp).

SEX is :male (default) or :female: the average man or woman of the US Army survey ANSUR II
(175.6 cm and 85.5 kg; 162.8 cm and 67.8 kg).  HEIGHT (cm, default the sex's mean stature)
scales every length.  MASS (kg) scales the girths, the belly's most and the head's and
hands' least, so that the figure's volume is MASS / *BODY-DENSITY* litres; without it the
figure has its sex's build at any height (the mean mass scaled by the height's cube).
Every figure has the same parts, joints and names.

The rest pose has the arms along x, so lowering the right arm to the side is +80 about y
and the left arm's -80; a right elbow flexes forward with +z (upward with -y), a left with
-z (+y); knees bend with negative x, hips lift the thigh forward with positive x, the head
nods forward with negative x.  The joint tree runs from the chest: arms from the shoulders,
the head from the neck joint, and pelvis and legs from the waist."
  (body-check-arguments sex height mass)
  (let ((height (or height (body-sex-entry sex :stature))))
    (let ((morph (body-morph-for sex height mass)))
      (let* ((*body-scale* (/ height 175.6))
             (*body-morph* morph)
             (*body-girth-scale* (if morph
                                     (* (getf morph :scale) (body-arm-girth-at 95))
                                     *body-scale*))
             (body (let ((*body-part* :trunk)) (make-chest))))
        (let ((*body-part* :arm))
          (setq body (apply #'glue body (make-arm-chain :right)))
          (setq body (apply #'glue body (append (make-arm-chain :left) (list :at "start")))))
        ;; the neck is glued straight onto the chest and the joint is above it: parts glued
        ;; without a null solid between them do not follow each other's joints
        (setq body (glue body (let ((*body-part* :neck)) (make-neck))
                         ;; the neck joint's ring is the head's, so a neck slimmer or
                         ;; fuller than the head widens or narrows below the joint
                         (let ((*body-part* :head)) (make-neck-joint))
                         (let ((*body-part* :head)) (make-head)) :at "neck"))
        (let ((*body-part* :trunk))
          (setq body (glue body (make-abdomen) (make-waist-joint) (make-pelvis) :at "abdomen")))
        (let ((*body-part* :leg))
          (setq body (apply #'glue body (append (make-leg-chain :right) (list :at "right-leg"))))
          (setq body (apply #'glue body (append (make-leg-chain :left) (list :at "left-leg")))))
        (body-touch-up body)))))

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
