;;; muscles.lisp -- the joint table and the muscle deformation functions of the body
;;; (lisp/body.lisp).  Everything here is meant to be tuned by eye: change a number, rebuild
;;; the figure, pose it, render, look.
;;;
;;; A muscle function takes the joint's axis and angle in degrees and returns the property
;;; list (:parent-shift m1 :child-shift m2 :parent-scale s1 :child-scale s2 :pivot-shift
;;; (dx dy dz) :coefficient c) the modeller applies: a shift moves the connection plate on
;;; that side of the joint along its part's axis, positive toward the joint; a scale grows it
;;; about its centroid; the pivot shift moves the point the joint turns about (the shoulder's
;;; girdle); a coefficient turns the joint ring by c times this axis's angle instead of the
;;; joint's coefficient.
;;; The control plates then rescale so that the joint region keeps its volume.
;;;
;;; Angles are those of the right side.  The figure's left side is its mirror image in the
;;; plane x = 0, and a mirror keeps a rotation about x but turns one about y or z the other
;;; way, so the left joints get the same table with the y and z limits negated (see
;;; JOINT-LIMITS) and the muscle functions look only at the size of a hinge's angle.

(defun flex-fraction (degrees full)
  "How far a hinge is bent, 0 at rest and 1 at FULL degrees either way."
  (/ (abs degrees) full))

(defun elbow-muscle (axis degrees)
  "The paper's elbow (Fig. 7b): flexed, the upper arm's plate next to the elbow moves away
from it (m1 < 0) and the forearm's plate slides toward and onto the elbow ring (m2 > 0),
which makes the crease on the inside of the elbow.  Twisting the forearm about its own
axis (x) leaves the plates alone."
  (if (eq axis :x)
      nil
      (let ((f (flex-fraction degrees 90)))
        (list :parent-shift (* -0.6 f)
              :child-shift (* 1.6 f)
              :child-scale (+ 1 (* 0.06 f))))))

(defun knee-muscle (axis degrees)
  "The knee works like the elbow: bent, the thigh's plate above the knee moves up and away
and the shank's plate slides up onto the knee ring (the crease at the back of the knee)."
  (if (eq axis :x)
      (let ((f (flex-fraction degrees 90)))
        (list :parent-shift (* -0.6 f)
              :child-shift (* 1.5 f)
              :child-scale (+ 1 (* 0.04 f))))
      nil))

(defun left-shoulder-muscle (axis degrees)
  "The left shoulder's muscle: SHOULDER-MUSCLE given the angle the right side would have
(a mirror keeps rotations about x and reverses those about y and z), its pivot shift
mirrored in x."
  (let* ((e (shoulder-muscle axis (if (eq axis :x) degrees (- degrees))))
         (p (getf e :pivot-shift)))
    (when p
      (setf (getf e :pivot-shift) (list (- (first p)) (second p) (third p))))
    e))

(defparameter *shoulder-girdle*
  '(:glenoid (2.0 -5.0 11.0) :clavicle (-10.0 -1.0 11.0) :share 1/3)
  "How the shoulder girdle carries a rising arm, as offsets in the average man's
centimetres from the shoulder joint's pivot (which lies below and in front of the arm, for
the lowered arm): the humerus turns about :GLENOID, the top of the arm at the joint ring,
and the clavicle with the scapula turns the glenoid up about :CLAVICLE, 12 cm nearer the
midline, by :SHARE of the elevation (the scapulohumeral rhythm: about one degree of the
girdle for two of the humerus).")

(defun turn-about-y (degrees v)
  "The vector V = (x y z) turned DEGREES about the y axis (right-handed)."
  (let* ((a (* pi (/ degrees 180))) (c (cos a)) (s (sin a)))
    (list (+ (* c (first v)) (* s (third v)))
          (second v)
          (- (* c (third v)) (* s (first v))))))

(defun girdle-pivot-shift (degrees)
  "The pivot shift that turns a rising arm as the shoulder girdle does (*SHOULDER-GIRDLE*):
the humerus by (1 - share) DEGREES about the glenoid, then the glenoid with it by share
DEGREES about the clavicle's centre.  Two turns about parallel axes are one turn by their
sum about a third centre C, the fixed point of the composite map p -> R p + t, i.e. the
solution of (I - R) C = t in the plane of the turn; C is returned as the offset from the
pivot (y 0: a turn about y does not see it)."
  (let* ((g (getf *shoulder-girdle* :glenoid))
         (k (getf *shoulder-girdle* :clavicle))
         (share (getf *shoulder-girdle* :share))
         ;; the pivot itself (the origin of the offsets) carried by both turns
         (q (mapcar #'+ g (turn-about-y (* (- 1 share) degrees) (mapcar #'- g))))
         (tr (mapcar #'+ k (turn-about-y (* share degrees) (mapcar #'- q k))))
         (a (* pi (/ degrees 180)))
         (c (- 1 (cos a)))
         (s (sin a))
         ;; I - R in (x z) is ((c -s) (s c)); its determinant is c^2 + s^2 = 2 (1 - cos a)
         (det (+ (* c c) (* s s))))
    (list (/ (+ (* c (first tr)) (* s (third tr))) det)
          0
          (/ (- (* c (third tr)) (* s (first tr))) det))))

(defun shoulder-muscle (axis degrees)
  "The shoulder turns a lowered arm about a pivot a little below the arm's axis and in
front of it (see *ARM-JOINTS*), so a lowered arm hangs clear of the chest, and its joint
ring does not turn (coefficient 0): the whole bend is taken by the band between the ring
and the arm's first plate.  Lowering the arm about y shrinks the chest's shoulder cap by a
quarter and moves it 1 cm out over the arm, so the top of the shoulder rounds over the
deltoid instead of standing as a corner above it, and slides the arm's first plate 3.5 cm
away from the joint along the arm, so the underside of the band stretches into a soft
armpit instead of folding into the chest.  Raising it (y < 0 on the right) slides that
plate 1 cm out and moves the pivot to where the shoulder girdle turns the arm
(GIRDLE-PIVOT-SHIFT): about the top of the arm, whose root the girdle lifts, so the raised
arm rises clear of the trapezius and the neck instead of turning into them; the joint ring
turns with the rising arm by 0.3 of its angle (:coefficient), so that it does not stand out
under the arm as a disc, and the chest's shoulder cap narrows by up to a half, so that the
band from the cap to the turned ring does not swell (the joint region keeps its volume).  The angles
are the right side's: the left shoulder's muscle is LEFT-SHOULDER-MUSCLE, which mirrors
them.  Swinging the arm forward or back (z) slides and slims that plate likewise, so the
arm's inner side does not fold into the pectoral."
  (let ((f (flex-fraction degrees 90)))
    (case axis
      (:y (if (>= degrees 0)
              (list :parent-shift (* 1.0 f) :parent-scale (- 1 (* 0.25 f))
                    :child-shift (* -3.5 f))
              (list :child-shift (* -1.0 f) :pivot-shift (girdle-pivot-shift degrees)
                    :coefficient 0.3 :parent-scale (- 1 (* 0.5 f)))))
      (:z (list :child-shift (* -3.0 f) :child-scale (- 1 (* 0.1 f))))
      (t nil))))

(defun hip-muscle (axis degrees)
  "Lifting the thigh forward (x > 0) draws its top plate in toward the groin and slims it
by up to a fifth at 90 degrees, so the front of the thigh folds under the belly without
passing into it.  Drawing it back (at most 15 degrees) and the other axes leave the plates
alone."
  (if (and (eq axis :x) (> degrees 0))
      (let ((f (flex-fraction degrees 90)))
        (list :child-shift (* 0.8 f) :child-scale (- 1 (* 0.2 f))))
      nil))

(defun slide-muscle (axis degrees axes shift full)
  "The muscle of a joint that, turned about one of AXES, slides the plate after it SHIFT
centimetres toward its ring per FULL degrees either way (about another axis, nothing)."
  (if (member axis axes)
      (list :child-shift (* shift (flex-fraction degrees full)))
      nil))

(defun wrist-muscle (axis degrees)
  "A bent wrist draws the hand's first plate in toward the wrist ring."
  (slide-muscle axis degrees '(:y :z) 0.4 90))

(defun ankle-muscle (axis degrees)
  "Pointing or lifting the foot draws its first plate in toward the ankle ring."
  (slide-muscle axis degrees '(:x) 0.3 45))

(defun finger-mcp-muscle (axis degrees)
  "A finger's MCP flexed (about y) draws the plate after it 1 mm toward its ring at 90
degrees, so the crease folds on the palm side.  Spreading the finger (z) leaves the plates
alone."
  (slide-muscle axis degrees '(:y) 0.1 90))

(defun finger-muscle (axis degrees)
  "A finger's PIP or DIP flexed (about y) slims the plates on either side of it, each by a
fifth at 90 degrees, and moves each 1 mm away from the joint.  The joint's pivot lies on the
palm side, so the bend swings the back of the finger round a wide arc and grows the joint
region's volume (by a third at 100 degrees); slimming the plates next to the joint takes
much of that back, so the control plates keep the rest with a scale near 0.9 instead of
shrinking to a wasp waist, and moving the plates apart keeps the two segments' palm sides
from meeting in the crease."
  (if (eq axis :y)
      (let ((f (flex-fraction degrees 90)))
        (list :parent-shift (* -0.1 f) :child-shift (* -0.1 f)
              :parent-scale (- 1 (* 0.2 f)) :child-scale (- 1 (* 0.2 f))))
      nil))

(defun thumb-muscle (axis degrees)
  "The thumb's joints flex across the palm about z: like a finger's, the plate after the
joint slides toward its ring.  The CMC's other axes leave the plates alone."
  (slide-muscle axis degrees '(:z) 0.15 90))

(defun neck-muscle (axis degrees)
  "Nodding or tilting the head draws the jaw's plate in toward the neck ring a little."
  (if (eq axis :z)
      nil
      (list :child-shift (* 0.3 (flex-fraction degrees 45)))))

(defun waist-muscle (axis degrees)
  "Bending at the waist draws the abdomen's lowest plate down toward the waist ring.  (The
pelvis side of the waist is a side face of the pelvis, the end of the joint region: a
shift there would deform the pelvis, so it is left alone.)"
  (if (eq axis :z)
      nil
      (list :parent-shift (* 0.4 (flex-fraction degrees 45)))))

;;; The joint table: (joint coefficient axes limits muscle [left-muscle]), for the right
;;; side and the midline.  COEFFICIENT is the joint rotation coefficient (the ring turns by this times the
;;; angle; the paper's elbow has 0.5).  LIMITS are (axis min max) in degrees from the rest
;;; pose -- the figure stands with its arms out (a T-pose), so lowering the right arm to the
;;; side is +80 to +90 about y, and the right elbow flexes forward about z (+) or, as in the
;;; paper's figure, upward about y (-).
;;;
;;; The ranges are the clinical ones (the American Academy of Orthopaedic Surgeons' table
;;; and Norkin & White's goniometry norms, the Merck Manual's table for hip, knee and ankle):
;;;   neck      flexion 45, extension 45, lateral flexion 45 each side, rotation 60 each side;
;;;             the head nods forward with -x.
;;;   waist     the trunk bends forward 80 and back 30 (the lumbar spine with the pelvis
;;;             tilting), sideways 35, turns 40.  The pelvis hangs below the waist, so the
;;;             trunk bending forward over it is +x (the pelvis's front turns up).
;;;   shoulder  from the T-pose: down to the side +90 (and 5 beyond, across the body), up to
;;;             the full 180 of abduction at -90; forward (horizontal flexion) to 120, back 60;
;;;             about its own axis, medial and lateral rotation 90 (Norkin & White 70 / 90).
;;;   elbow     flexion 150, extension 0 (a little hyperextension, 10); forearm pronation and
;;;             supination 80.
;;;   wrist     flexion 80, extension 70, radial deviation 20, ulnar 30.
;;;   hip       flexion 125 (+x), hyperextension 15; abduction 45, adduction 30; medial and
;;;             lateral rotation 45.
;;;   knee      flexion 135 (-x), no hyperextension.
;;;   ankle     plantarflexion 50 (-x), dorsiflexion 20; inversion 35, eversion 25.
;;;   fingers   (AAOS, Norkin & White) MCP flexion 90 (+y on the right: the palms face down,
;;;             so the fingers curl toward -z), hyperextension 30, abduction and adduction
;;;             20 (z); PIP flexion 100, no hyperextension; DIP flexion 90, extension 10.
;;;   thumb     its nail faces the thumb's side at rest, so it flexes across the palm
;;;             about z (-z on the right): CMC flexion 15, extension 45 (radial abduction),
;;;             palmar abduction 60 (+y, toward the palm), opposition turns it 45 about
;;;             x; MCP flexion 50, hyperextension 10; IP flexion 80, hyperextension 20.
(defparameter *joint-table*
  '((neck     0.5 (:x :y :z) ((:x -45 45) (:y -45 45) (:z -60 60))    neck-muscle)
    (waist    0.5 (:x :y :z) ((:x -30 80) (:y -35 35) (:z -40 40))    waist-muscle)
    (shoulder 0   (:x :y :z) ((:x -90 90) (:y -90 95) (:z -60 120))   shoulder-muscle
              left-shoulder-muscle)
    (elbow    0.5 (:x :y :z) ((:x -80 80) (:y -150 10) (:z -10 150))  elbow-muscle)
    (wrist    0.5 (:x :y :z) ((:x -80 80) (:y -70 80) (:z -30 20))    wrist-muscle)
    (hip      0.5 (:x :y :z) ((:x -15 125) (:y -45 30) (:z -45 45))   hip-muscle)
    (knee     0.5 (:x)       ((:x -135 0))                            knee-muscle)
    (ankle    0.5 (:x :y)    ((:x -50 20) (:y -25 35))                ankle-muscle)
    (finger-mcp 0.5 (:y :z)  ((:y -30 90) (:z -20 20))                finger-mcp-muscle)
    (finger-pip 0.5 (:y)     ((:y 0 100))                             finger-muscle)
    (finger-dip 0.5 (:y)     ((:y -10 90))                            finger-muscle)
    (thumb-cmc  0.5 (:x :y :z) ((:x -45 10) (:y -10 60) (:z -15 45))  thumb-muscle)
    (thumb-mcp  0.5 (:z)     ((:z -50 10))                            thumb-muscle)
    (thumb-ip   0.5 (:z)     ((:z -80 20))                            thumb-muscle))
  "(joint coefficient axes limits muscle) for every kind of joint of the body, right side.")

(defun joint-entry (kind)
  "The joint table's entry for KIND (a symbol such as ELBOW)."
  (or (dolist (e *joint-table* nil)
        (when (string-equal (first e) kind) (return e)))
      (error "joint-entry: no joint ~a in *joint-table*" kind)))

(defun joint-coefficient (kind) (second (joint-entry kind)))
(defun joint-axes (kind) (third (joint-entry kind)))
(defun joint-muscle (kind &optional (side :right))
  "KIND's muscle function for SIDE: the table's sixth element for the left side when the
entry has one (a muscle that tells raising from lowering needs the angle mirrored)."
  (let ((e (joint-entry kind)))
    (if (and (eq side :left) (nth 5 e)) (nth 5 e) (fifth e))))

(defun joint-limits (kind &optional (side :right))
  "KIND's limits for SIDE: the left side's y and z ranges are the right's mirrored."
  (let ((limits (fourth (joint-entry kind))))
    (if (eq side :left)
        (mapcar (lambda (l)
                  (if (eq (first l) :x)
                      l
                      (list (first l) (- (third l)) (- (second l)))))
                limits)
        limits)))
