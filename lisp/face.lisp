;;; face.lisp -- the head with a face, loaded by body.lisp: the skull skinned through
;;; sixteen-point rings from the neck to the crown, the face made on those rings by moving
;;; control vertices (the paper designs relief by picking vertices and moving them): a nose
;;; with its bridge, tip and the wings of the nostrils, eye sockets (a hollow under a brow
;;; ridge), upper and lower lips with the mouth line between them, a chin and the jaw line;
;;; and the ears, two small solids skinned from ovals and glued straight onto connection
;;; faces on the sides of the skull.
;;;
;;; Numbers are centimetres in the figure's frame (x to its right, y to its front, z up),
;;; an average man's: stature 175.6 at the crown, eyes 164.2, ear hole 162.5, chin 152.0.
;;; Every point goes through BODY-POINT (HEAD-POINT), so the head follows the figure
;;; MAKE-BODY builds: its length scale, and for a woman or a given mass the head's own share
;;; of the change.

(defvar *head-scale* nil
  "The head's own length scale, or NIL for *BODY-SCALE*: for a figure whose head is not in
proportion to its stature (a woman's head, 14.8 x 19.0 cm at a stature of 162.8, is 0.96 of
a man's where her stature is 0.93 of his).  The head is scaled by it about the neck joint's
centre, which stays where *BODY-SCALE* puts it.")

(defparameter *head-anchor* '(0 0.3 154.4)
  "The point about which *HEAD-SCALE* scales the head: the neck joint's centre.")

(defun head-point (x y z)
  "A point of the head (figure centimetres), scaled by *BODY-SCALE*, or about
*HEAD-ANCHOR* by *HEAD-SCALE* when that is set."
  (if (null *head-scale*)
      (body-point x y z)
      (mapcar (lambda (c a) (+ (* *body-scale* a) (* *head-scale* (- c a))))
              (list x y z) *head-anchor*)))

(defun head-length (d)
  "A length D of the head (centimetres), scaled as HEAD-POINT scales the head."
  (* (or *head-scale* *body-scale*) d))

(defparameter *head-columns* '(0 12 25 40 58 80 110 145 180)
  "Where the points of a head ring stand on its right half, in degrees round from the
front (0) by the right side (90) to the back (180): close together in front, where the
face needs them (the nose's side at 12, the eye and the corner of the mouth at 25).")

(defparameter *face-flatness* 2.4
  "How flat the front half of each head ring is: 2 an ellipse, more a fuller front (as the
superellipse of BODY-RING's POWER), so the cheeks come forward beside the nose and mouth.")

;; Each ring is (zf zb a yf yb lift [columns]): the front point at height ZF, the back at
;; ZB (the ring tilts between, as the jaw rises to the ear and the nape) and its sides LIFT
;; higher still (the jaw line curves up to the angle of the jaw); A is the half breadth, YF
;; and YB the front and the back.  Every ring has sixteen points, at *HEAD-COLUMNS* or at
;; COLUMNS: the ring where the neck joins has its points halfway between the head's columns
;; and the neck joint's (an octagon that glue resamples to sixteen, a point on each edge,
;; every 22.5 degrees), so that neither the band from the joint nor the one to the jaw
;; twists (a twisted band folds into a crease under the jaw).
(defparameter *head-rings*
  '((152.2 158.2 6.45 7.8 -5.9 0.8 (0 17 35 54 74 96 122 151 180)) ; 0 the neck's join
    (152.0 158.8 6.4 9.4 -6.1 1.3)     ; 1 under the chin: the jaw line
    (153.4 159.3 6.5 10.8 -6.4 1.2)    ; 2 the chin
    (154.9 159.8 6.6 10.8 -6.8 1.1)    ; 3 the groove under the lower lip
    (155.9 160.3 6.7 10.9 -7.2 0.9)    ; 4 the lower lip
    (156.8 160.8 6.8 11.0 -7.6 0.7)    ; 5 the mouth line
    (157.8 161.3 6.9 11.0 -8.0 0.5)    ; 6 the upper lip
    (159.0 161.9 7.0 11.0 -8.5 0.3)    ; 7 the base of the nose
    (160.6 162.6 7.2 11.0 -8.8 0.1)    ; 8 the tip of the nose
    (162.6 163.4 7.4 10.8 -9.1 0)      ; 9 the bridge, the cheekbones
    (164.4 164.9 7.6 10.5 -9.6 0)      ; 10 the eyes
    (166.2 166.5 7.8 10.7 -9.9 0)      ; 11 the brow
    (168.6 168.6 7.9 10.4 -10.0 0)     ; 12 the forehead
    (171.5 171.5 7.2 8.8 -8.9 0)       ; 13 the top of the forehead
    (174.4 174.4 4.8 5.6 -5.8 0)       ; 14 below the crown
    (175.9 175.9 2.4 2.8 -2.9 0))      ; 15 the crown
  "The head's rings from the neck to the crown, each (zf zb a yf yb lift [columns]).")

;; The face: control vertices of the rings moved, each (ring column dx dy dz) on the right
;; half (the left is its mirror; columns 0 and 8 lie on the midline).
(defparameter *face-touches*
  '((2 0 0 0.7 -0.2)     ; the point of the chin
    (2 1 0 0.4 -0.2)
    (3 0 0 -0.4 0)       ; the groove under the lower lip
    (4 0 0 0.7 0)        ; the lower lip
    (4 1 0 0.6 0)
    (5 0 0 -0.8 0)       ; the mouth line
    (5 1 0 -0.8 0)
    (5 2 0 -0.2 0)       ; the corners of the mouth
    (4 2 0 -0.2 0)
    (6 2 0 -0.2 0)
    (4 3 0 0.15 0)       ; the cheeks beside them
    (5 3 0 0.15 0)
    (6 3 0 0.15 0)
    (6 0 0 0.8 0)        ; the upper lip
    (6 1 0 0.3 0)
    (7 0 0 -0.8 -0.2)    ; the columella, under the tip
    (7 1 0.4 1.6 0)      ; the wings of the nostrils
    (8 0 0 3.8 0)        ; the tip of the nose
    (8 1 0 1.6 0)        ; its sides
    (9 0 0 2.3 0)        ; the bridge
    (9 1 0 0.8 0)
    (10 0 0 -0.1 0)      ; the root of the nose, between the eyes
    (10 1 0 -0.9 0)      ; the inner corner of the eye socket
    (10 2 0 -2.8 0)      ; the eye socket's hollow
    (10 3 0 -0.9 0)      ; its outer corner
    (9 2 0 -0.6 0)       ; the cheek under the eye
    (9 3 0 0.2 0)        ; the cheekbone
    (9 4 0 0.3 0)
    (11 0 0 0.3 0)       ; the glabella
    (11 1 0 0.6 0)       ; the brow ridge over the eye
    (11 2 0 1.0 0)
    (11 3 0 0.5 0)
    (1 4 0.3 0 0)        ; the angle of the jaw
    (2 4 0.2 0 0))
  "The control vertices that make the face, each (ring column dx dy dz).")

(defun face-ring-half (index)
  "The right half of head ring INDEX as points (x y z), front to back, touched."
  (let* ((spec (nth index *head-rings*))
         (zf (first spec)) (zb (second spec)) (a (third spec))
         (yf (fourth spec)) (yb (fifth spec))
         (yc (/ (+ yf yb) 2))
         (lift (nth 5 spec))
         (columns (or (nth 6 spec) *head-columns*))
         (col 0))
    (mapcar (lambda (deg)
              (let* ((th (* pi (/ deg 180)))
                     (c (cos th))
                     (x (* a (sin th)))
                     (y (+ yc (* (if (> c 0) (body-super c *face-flatness*) c) (/ (- yf yb) 2))))
                     (z (+ zf (* (- zb zf) (/ (- 1 c) 2)) (* lift (sin th))))
                     (p (list (if (= deg 0) 0 (if (= deg 180) 0 x)) y z)))
                (dolist (tch *face-touches*)
                  (when (and (= (first tch) index) (= (second tch) col))
                    (setq p (mapcar #'+ p (nthcdr 2 tch)))))
                (setq col (+ col 1))
                p))
            columns)))

(defun body-head-ring (half)
  "The plate through the right half-ring HALF (points (x y z) from the front on the
midline round the right side to the back on the midline) and its mirror image."
  (let ((right (subseq half 1 (- (length half) 1))))
    (plate (mapcar (lambda (p) (apply #'head-point p))
                   (append (list (first half)) right (last half)
                           (reverse (mapcar (lambda (p) (list (- (first p)) (second p) (third p)))
                                            right)))))))

(defparameter *head* nil
  "The head's half-rings, as made from *HEAD-RINGS* and *FACE-TOUCHES* (set by MAKE-HEAD).")

;; The ears: rings of the right ear as (dx dy dz ry rz), each offset from the centre of its
;; connection face and its semi-axes along y and z; the left ear is the mirror.  The ear
;; leans back (its rings move back as they go out) and stands off the skull at its rim.
(defparameter *ear-rings*
  '((0.35 0.0 0.0 1.5 1.6)
    (1.1 -0.6 0.1 2.0 3.3)
    (1.9 -1.1 0.1 1.8 3.2)
    (2.3 -1.3 0.1 1.1 2.3))
  "The right ear's rings, root to rim, each (dx dy dz ry rz) from its connection face.")

(defparameter *ear-face* '((8 9 10) (5 6))
  "The head's faces the ear is glued on: those between rings 8-10 and columns 5-6.")

(defun face-mean (points)
  "The mean of POINTS, a list of (x y z)."
  (let ((n (length points)))
    (mapcar (lambda (k) (/ (reduce #'+ (mapcar (lambda (p) (nth k p)) points)) n)) '(0 1 2))))

(defun face-ear (head side)
  "HEAD with the ear of SIDE (:right or :left) glued on its side: the faces of *EAR-FACE*
merged into the connection face SIDE-ear (picked with FACES-BETWEEN-RINGS) and the
ear skinned through *EAR-RINGS* glued onto it."
  (let* ((sign (if (eq side :right) 1 -1))
         (name (body-side-name side "ear"))
         (corner (lambda (ring col)
                   (let ((p (nth col (nth ring *head*))))
                     (head-point (* sign (first p)) (second p) (third p)))))
         (rings (first *ear-face*))
         (cols (second *ear-face*))
         (centre (face-mean (mapcan (lambda (r) (mapcar (lambda (c) (funcall corner r c)) cols))
                                    rings)))
         ;; a ring's plate runs from the front round the right side to the back and on
         ;; round the left: the left's mirror of column C is position 16 - C
         (positions (mapcar (lambda (c) (if (> sign 0) c (- 16 c))) cols))
         (faces (faces-between-rings head "head" (first rings) (car (last rings))
                                     :from (reduce #'min positions) :to (reduce #'max positions)))
         (plates (mapcar (lambda (r)
                           (let ((c (list (+ (first centre) (* sign (head-length (first r))))
                                          (+ (second centre) (head-length (second r)))
                                          (+ (third centre) (head-length (third r))))))
                             (plate (mapcar (lambda (k)
                                              (let ((th (* pi (/ (+ 90 (* 60 k)) 180))))
                                                (list (first c)
                                                      (+ (second c) (* (head-length (fourth r)) (cos th)))
                                                      (+ (third c) (* (head-length (fifth r)) (sin th))))))
                                            '(0 1 2 3 4 5))
                                    :center c)))
                         *ear-rings*)))
    (glue (connection head faces :name name) (skin plates :name name) :at name)))

(defun make-head ()
  "The head: the skull skinned through the rings of *HEAD-RINGS* (from the ring where
the neck joins to the crown), the face made by the control vertices
*FACE-TOUCHES* moved on them, and the ears (parts right-ear and left-ear, *EAR-RINGS*)
glued straight onto connection faces on its sides.  Its face \"start\" joins the neck."
  (setq *head* (let ((rings nil))
                 (dotimes (i (length *head-rings*) (nreverse rings))
                   (push (face-ring-half i) rings))))
  (let ((head (skin (mapcar #'body-head-ring *head*) :name "head")))
    (face-ear (face-ear head :right) :left)))
