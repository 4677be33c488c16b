;;; hand.lisp -- the figure's hands (loaded by body.lisp): a palm of five sections across the
;;; hand, and a thumb and four fingers of three segments each, joined to the palm and to each
;;; other by null solids: MCP, PIP and DIP for the fingers, CMC, MCP and IP for the thumb.
;;; Each finger is glued onto a quad of the palm's knuckle edge that glue resamples to the
;;; finger's hexagons, as the paper joins the smaller plates of fingers to a hand (its Fig. 2b).
;;;
;;; Coordinates here are the hand's own, in centimetres from the wrist's pivot: U along the
;;; hand (out along the arm, toward the fingertips), V toward the thumb (the figure's front,
;;; +y), W toward the back of the hand (up, +z: the T-pose has the palms down).  HAND-POINT
;;; takes them to the figure's frame for either side; lengths scale with *BODY-SCALE*, the
;;; offsets across the hand (V and W) also with BODY-LIMB-GIRTH.

(defvar *body-girth-scale* 1.0
  "The girth of the figure's hands and feet against the average man's, while MAKE-BODY
builds it (its length scale included).")

(defun body-limb-girth ()
  "The factor a hand's or foot's offsets across it take beyond BODY-POINT: *BODY-GIRTH-SCALE*
over *BODY-SCALE*, so a hand built alone under a bound *BODY-GIRTH-SCALE* is that much
broader; 1 while MAKE-BODY maps the figure (*BODY-MORPH*), whose map already gives the hand
and foot the figure's girth."
  (if (and (boundp '*body-morph*) *body-morph*) 1 (/ *body-girth-scale* *body-scale*)))

(defparameter *palm*
  ;; The palm's sections, from the little finger's side to the thumb's, as (v thick
  ;; wrist-u knuckle-u): each section is a hexagon in the plane V = v, through the wrist
  ;; (back and palm side), the middle of the back and of the palm, and the knuckle (back and
  ;; palm side).  THICK scales the section's height; WRIST-U and KNUCKLE-U are where it
  ;; starts and ends along the hand.  The middle three sections' wrist edges make the palm's
  ;; wrist face; the strips between the sections end in the four fingers' faces; the last
  ;; section is the thumb's face (the thenar side).
  '((-4.45 0.75 3.4 9.4) (-2.35 0.95 2.0 10.4) (-0.1 1.0 1.7 10.8)
    (2.15 0.95 2.0 10.6) (4.3 0.8 3.6 8.4)))

(defparameter *palm-profile*
  ;; (du w) of the six points of a palm section, from the wrist's back round the knuckle to
  ;; the wrist's palm side: DU is added to the section's wrist-u (points 0, 1, 4, 5, the
  ;; first and last halves measured from the wrist) or knuckle-u (points 2, 3).
  '((0 1.45) (3.6 1.55) (0 1.2) (0.8 -1.05) (3.9 -1.65) (0 -1.3)))

(defparameter *fingers*
  ;; (name v mcp pip dip tip width height): the finger's line V across the hand, its joints'
  ;; pivots' U and the tip's, and its proximal phalanx's semi-axes (across, and back to
  ;; palm).  The middle finger is 19.3 from the wrist's centre to its tip (the hand length
  ;; of the ANSUR II men); the phalanges of each are about 0.5, 0.3 and 0.2 of the finger,
  ;; as a hand's are.  The MCP's pivot is not the metacarpal head's centre (de Leva's wrist
  ;; to third metacarpale, 8.7, about 9.6 here) but 0.9 to 1.4 cm beyond it, near the palm's
  ;; knuckle edge: the palm is rigid out to that edge, so a finger turning about a pivot
  ;; deeper in the palm swings its base out of the rigid palm and stretches the MCP's short
  ;; joint region into a thin web; nearer the edge the fist closes with its tips short of
  ;; the palm (each pivot as far forward as lets its fingertip clear the palm in the fist).
  '((index   3.25 10.4 13.8 16.05 18.6 0.98 0.88)
    (middle  1.05 10.6 14.4 16.95 19.6 1.0 0.9)
    (ring   -1.2 10.2 13.8 16.25 18.7 0.95 0.86)
    (little -3.4 10.0 13.4 15.05 16.8 0.82 0.76)))

(defparameter *finger-pivot-depths* '(0.6 0.7 0.6)
  "How far toward the palm the pivots of a finger's MCP, PIP and DIP lie, in the finger's
half-height (a pivot's w is minus this times the HEIGHT of *FINGERS*; the finger's axis is
at w = -0.1).  Bending about a pivot below the axis grows the joint region's volume
(the region's cross-section sweeps an arc about the pivot: about the bend's angle times its
area times the pivot's depth), which the control plates must take back; at the depths
0.9, 0.85 and 0.75 that grew the regions (only 1.5 to 2 cm long) by 63 % (MCP at 90), 47 %
(PIP at 100) and 24 % (DIP at 90) of their rest volume, more than shrinking the plates to
0.2 takes away.  A pivot on the axis grows nothing, but then the palm sides of the two
segments pass through each other when bent far: these depths keep the palm side clear.")

;; The thumb.  Its nail faces the thumb's side, so it bends across the palm about z.  The
;; CMC's joint ring lies on the palm's thumb face and the MCP's beyond the thenar; the
;; metacarpal's rings turn from the one to the other (THUMB-METACARPAL-RINGS), so that the
;; web between thumb and index finger runs out from the index finger's knuckle.  The
;; phalanges lie along the thumb's line from the MCP.
(defparameter *thenar* '((6.4 4.5 -0.15 88 2.5 1.05) (6.4 4.65 -0.15 87 2.5 1.05)
                         (6.4 4.8 -0.15 85 2.5 1.05 t) (6.4 4.95 -0.15 83 2.48 1.05))
  "The rings (u v w direction width height [control]) of the thenar, the part glued
straight onto the palm's thumb face (no joint between them) that ends in the CMC's joint:
its control plate holds the CMC's volume on the palm's side.")
(defparameter *thumb-cmc* '(6.4 5.2 -0.15 80 2.45 1.05)
  "The CMC's joint ring (u v w direction width height): at the end of the thenar.")
(defparameter *thumb-line* '((9.1 7.3 -0.45) 25)
  "The thumb's MCP centre (u v w) and its line's direction (degrees from the hand's axis).")
(defparameter *thumb-phalanges*
  ;; (s width height [control]) along the line from the MCP; the joints at 0 (MCP) and 3.2
  ;; (IP) -- the proximal phalanx 3.2 long, the distal with its pulp 2.75
  '(((0.45 1.12 1.0) (0.95 1.12 1.0 t) (1.65 1.08 0.98) (2.35 1.05 0.95 t) (2.8 1.0 0.92))
    ((3.6 1.0 0.88) (4.05 1.0 0.86 t) (5.4 0.95 0.8) (5.95 0.55 0.45))))
(defparameter *thumb-joint-rings* '((0 1.12 1.0) (3.2 1.0 0.9))
  "The rings of the thumb's MCP and IP (s width height).")
(defparameter *thumb-pivots* '((4.6 4.65 -0.6) (9.45 6.45 -0.45) (12.3 7.9 -0.45))
  "The pivots of CMC (at the base of the first metacarpal, by the wrist), MCP and IP (on
the palm side of the thumb, the inside of its bend).")

(defun thumb-line-ring (spec)
  "The ring (u v w direction width height [control]) at SPEC (s width height [control]) on
the thumb's line."
  (let* ((c (first *thumb-line*))
         (a (* pi (/ (second *thumb-line*) 180)))
         (s (first spec)))
    (list (+ (first c) (* s (cos a))) (+ (second c) (* s (sin a))) (third c)
          (second *thumb-line*) (second spec) (third spec) (fourth spec))))

(defun thumb-metacarpal-rings ()
  "The metacarpal's rings, between the CMC's ring and the MCP's: each of centre,
direction and size a fraction of the way from the one to the other; the middle two are
control plates."
  (let ((from *thumb-cmc*)
        (to (thumb-line-ring (first *thumb-joint-rings*))))
    (mapcar (lambda (tc)
              (append (mapcar (lambda (x y) (+ x (* (first tc) (- y x))))
                              (subseq from 0 6) (subseq to 0 6))
                      (list (second tc))))
            '((0.2 t) (0.35 t) (0.55 nil) (0.7 t) (0.88 nil)))))

(defparameter *hand-poses*
  '(("open" (("thumb-cmc" :z 10) ("index-mcp" :z 12) ("ring-mcp" :z -8) ("little-mcp" :z -16)))
    ("fist" (("index-mcp" :y 90) ("index-pip" :y 100) ("index-dip" :y 65)
             ("middle-mcp" :y 90) ("middle-pip" :y 100) ("middle-dip" :y 65)
             ("ring-mcp" :y 90) ("ring-pip" :y 100) ("ring-dip" :y 65)
             ("little-mcp" :y 90) ("little-pip" :y 100) ("little-dip" :y 65)
             ("thumb-cmc" :x -40) ("thumb-cmc" :y 35) ("thumb-cmc" :z -5)
             ("thumb-mcp" :z -48) ("thumb-ip" :z -55)))
    ("pointing" (("middle-mcp" :y 90) ("middle-pip" :y 100) ("middle-dip" :y 65)
                 ("ring-mcp" :y 90) ("ring-pip" :y 100) ("ring-dip" :y 65)
                 ("little-mcp" :y 90) ("little-pip" :y 100) ("little-dip" :y 65)
                 ("thumb-cmc" :x -40) ("thumb-cmc" :y 35) ("thumb-cmc" :z -5)
                 ("thumb-mcp" :z -48) ("thumb-ip" :z -55))))
  "The hand poses, as (name angles), ANGLES a list (joint axis degrees) of the right hand's
joints without their side (index-mcp for right-index-mcp): an open hand with the fingers
spread; a fist, every finger's MCP at 90, PIP 100 and DIP 65, the thumb turned across the
palm (CMC -40 about x, 35 about y, -5 about z) and bent (MCP -48, IP -55) over the index
and middle fingers; and a hand pointing with its index finger, the fist with the index
straight.  HAND-POSE makes a POSE list of
one for either hand or both.")

(defun hand-pose (name &optional (sides '(:right :left)))
  "The POSE list of the hand pose NAME (a name in *HAND-POSES*) for the hands of SIDES:
the right hand's angles as listed, the left's mirrored (its y and z angles negated)."
  (let ((entry (assoc name *hand-poses* :test #'string-equal)))
    (unless entry
      (error "hand-pose: no hand pose named ~s (the poses: ~{~a~^, ~})" name
             (mapcar #'first *hand-poses*)))
    (unless (and (listp sides) sides (every (lambda (s) (member s '(:right :left))) sides))
      (error "hand-pose: SIDES must be a list of :right and :left, got ~s" sides))
    (let ((result nil))
      (dolist (side sides (nreverse result))
        (dolist (a (second entry))
          (push (list (format nil "~(~a~)-~a" side (first a)) (second a)
                      (if (and (eq side :left) (not (eq (second a) :x))) (- (third a)) (third a)))
                result))))))

;;; ---------------------------------------------------------------------------------------

(defun hand-origin ()
  "The wrist's pivot (x y z) of the right arm at rest, unscaled (*ARM-JOINTS*)."
  (fifth (assoc 'wrist *arm-joints* :test #'string-equal)))

(defun hand-point (side u v w)
  "The figure's point for the hand coordinates (U V W) of SIDE's hand."
  (let ((o (hand-origin))
        (g (body-limb-girth)))
    (body-point (* (if (eq side :left) -1 1) (+ (first o) u))
                (+ (second o) (* g v))
                (+ (third o) (* g w)))))

(defun hand-plate (side points &key control)
  "The plate through the hand points POINTS (lists (u v w)) of SIDE: on the left the
mirror image, its points reversed so that it winds the same way about the mirrored chain."
  (let ((pts (mapcar (lambda (p) (hand-point side (first p) (second p) (third p))) points)))
    (plate (if (eq side :left) (reverse pts) pts) :control control)))

(defun hand-ring-points (center direction width height &optional (n 6))
  "The N points (u v w) of a ring about CENTER in the plane across the line turned
DIRECTION degrees from the hand's axis toward the thumb in the palm's plane, with semi-axes
WIDTH (in the palm's plane) and HEIGHT (toward the back of the hand) of its subdivided
ring: the first point on the back, then counter-clockwise about the line."
  (let* ((a (* pi (/ direction 180)))
         (across (list (- (sin a)) (cos a) 0))
         (up '(0 0 1))
         (rw (body-fatten width n))
         (rh (body-fatten height n))
         (pts nil))
    (dotimes (k n (nreverse pts))
      (let ((th (+ (/ pi 2) (/ (* 2 pi k) n))))
        (push (mapcar (lambda (c e1 e2) (+ c (* rw (cos th) e1) (* rh (sin th) e2)))
                      center across up)
              pts)))))

(defun hand-ring (side spec)
  "The plate of SIDE for the ring SPEC (u v w direction width height [control])."
  (hand-plate side (hand-ring-points (list (first spec) (second spec) (third spec))
                                     (fourth spec) (fifth spec) (nth 5 spec))
              :control (nth 6 spec)))

(defun hand-joint (kind side name plate pivot)
  "The null solid of the hand joint KIND (a row of *JOINT-TABLE*) named SIDE-NAME, at
PLATE, turning about the hand point PIVOT; its muscle scale is the figure's *BODY-SCALE*,
as the body's joints' (the finger muscles' millimetres are the average man's)."
  (null-solid plate
              :name (format nil "~(~a~)-~a" side name)
              :pivot (hand-point side (first pivot) (second pivot) (third pivot))
              :coefficient (joint-coefficient kind)
              :axes (joint-axes kind)
              :limits (joint-limits kind side)
              :muscle (joint-muscle kind side)
              :muscle-scale *body-scale*))

;;; ---------------------------------------------------------------------------------------
;;; The palm

(defun palm-section-points (spec)
  "The six hand points (u v w) of the palm section SPEC (v thick wrist-u knuckle-u)."
  (let ((k 0))
    (mapcar (lambda (p)
              (prog1 (list (+ (first p) (if (member k '(2 3)) (fourth spec) (third spec)))
                           (first spec)
                           (* (second spec) (second p)))
                (setq k (+ k 1))))
            *palm-profile*)))

(defun make-palm (side)
  "SIDE's palm, the part SIDE-hand: the sections of *PALM* skinned from the little finger's
side to the thumb's, with the faces start (the wrist's, for the carpus), index, middle,
ring and little (one quad each on the knuckle edge), thumb (the last section, for the
thenar) and SIDE-hand-ulnar (the first, the hand's outer edge)."
  (let* ((sections (mapcar (lambda (s) (hand-plate side (palm-section-points s))) *palm*))
         (palm (skin sections :name (body-side-name side "hand"))))
    (setq palm (rename-face (rename-face palm "start" (body-side-name side "hand-ulnar"))
                            "end" "thumb"))
    ;; the wrist's face: the strip of points 5 and 0 of sections 1 to 3; each knuckle's: the
    ;; quad of points 2 and 3 of two neighbouring sections
    (setq palm (body-merge-faces palm (body-side-name side "hand") 1 3 5 0 "start"))
    (let ((k 0))
      (dolist (f '("little" "ring" "middle" "index") palm)
        (setq palm (body-merge-faces palm (body-side-name side "hand") k (+ k 1) 2 3 f))
        (setq k (+ k 1))))))

;;; ---------------------------------------------------------------------------------------
;;; Fingers and thumb

(defun finger-base (spec)
  "Where the finger SPEC's first joint ring lies along the hand: just beyond the palm side
of its knuckle face, the strip of *PALM* between the sections its place in *FINGERS* gives
(the index finger's the last strip, by the thumb)."
  (let* ((strip (- (length *fingers*) 1 (position spec *fingers*)))
         (du (first (fourth *palm-profile*))))
    (+ du 0.75 (max (fourth (nth strip *palm*)) (fourth (nth (+ strip 1) *palm*))))))

(defun finger-segments (spec)
  "The three segments of the finger SPEC (name v mcp pip dip tip width height), each a list
of rings (u v w direction width height [control]), and the joint rings at MCP, PIP and DIP,
as (segments joints).  Each segment has a control plate next to each of its joints (a plain ring between them, so
the two joints' regions do not overlap), the tip a small last ring that rounds it."
  (destructuring-bind (name v mcp pip dip tip w h) spec
    (declare (ignore name))
    (let* ((base (finger-base spec))
           (hk -0.1)
           (ring (lambda (u s &optional control) (list u v hk 0 (* s w) (* s h) control)))
           (lp (- pip base)) (lm (- dip pip)) (ld (- tip dip)))
      (list (list (list (funcall ring (+ base (* 0.14 lp)) 1.0)
                        (funcall ring (+ base (* 0.32 lp)) 1.0 t)
                        (funcall ring (+ base (* 0.5 lp)) 0.95)
                        (funcall ring (- pip (* 0.28 lp)) 0.9 t)
                        (funcall ring (- pip (* 0.12 lp)) 0.88))
                  (list (funcall ring (+ pip (* 0.14 lm)) 0.88)
                        (funcall ring (+ pip (* 0.32 lm)) 0.88 t)
                        (funcall ring (+ pip (* 0.5 lm)) 0.84)
                        (funcall ring (- dip (* 0.27 lm)) 0.8 t)
                        (funcall ring (- dip (* 0.12 lm)) 0.78))
                  (list (funcall ring (+ dip (* 0.11 ld)) 0.78)
                        (funcall ring (+ dip (* 0.26 ld)) 0.78 t)
                        (funcall ring (- tip (* 0.24 ld)) 0.74)
                        (funcall ring (- tip (* 0.08 ld)) 0.42)))
            (list (funcall ring base 1.0) (funcall ring pip 0.88) (funcall ring dip 0.78))))))

(defparameter *finger-joint-kinds* '((finger-mcp "mcp") (finger-pip "pip") (finger-dip "dip"))
  "The joint table's kinds of a finger's three joints and the names they give its joints.")

(defparameter *thumb-segment-names* '("metacarpal" "proximal" "distal"))
(defparameter *finger-segment-names* '("proximal" "middle" "distal"))

(defun digit-chain (side digit segments joint-rings pivots kinds names)
  "The solids of one digit of SIDE's hand from its base to its tip: joint, segment,
joint, segment, joint, segment.  SEGMENTS are lists of ring specs, JOINT-RINGS ring specs,
PIVOTS hand points, KINDS rows of *JOINT-TABLE* with the joints' names, NAMES the parts'."
  (let ((result nil))
    (loop for segment in segments
          for ring in joint-rings
          for pivot in pivots
          for kind in kinds
          for name in names
          do (push (hand-joint (first kind) side (format nil "~(~a~)-~a" digit (second kind))
                               (hand-ring side ring) pivot)
                   result)
             (push (skin (mapcar (lambda (r) (hand-ring side r)) segment)
                         :name (format nil "~(~a~)-~(~a~)-~a" side digit name))
                   result))
    (nreverse result)))

(defun finger-knuckle (side spec)
  "The knuckle of SIDE's finger SPEC: a short part (SIDE-finger-knuckle) from the palm's
knuckle face to the MCP's joint, glued straight onto the palm (no joint between them), so
the MCP's joint region -- its rings from the connection ring back to the one beyond its
control plate -- stays off the palm and apart from its neighbours' and the wrist's."
  (let ((base (finger-base spec))
        (v (second spec))
        (w (nth 6 spec))
        (h (nth 7 spec)))
    (skin (mapcar (lambda (r)
                    (hand-ring side (list (- base (first r)) v -0.1 0 (* (second r) w)
                                          (* (second r) h) (third r))))
                  '((0.65 1.05 nil) (0.5 1.03 t) (0.35 1.02 t) (0.2 1.0 nil)))
          :name (format nil "~(~a~)-~(~a~)-knuckle" side (first spec)))))

(defun finger-chain (side spec)
  "The solids of SIDE's finger SPEC (a row of *FINGERS*), knuckle to fingertip."
  (let* ((parts (finger-segments spec))
         (v (second spec))
         (h (nth 7 spec)))
    (cons (finger-knuckle side spec)
          (digit-chain side (first spec) (first parts) (second parts)
                       ;; the pivots on the palm side of the finger, the inside of its bend
                       (mapcar (lambda (u depth) (list u v (* -1 depth h)))
                               (list (third spec) (fourth spec) (fifth spec))
                               *finger-pivot-depths*)
                       *finger-joint-kinds* *finger-segment-names*))))

(defun thumb-chain (side)
  "The solids of SIDE's thumb, CMC to its tip."
  (digit-chain side 'thumb
               (cons (thumb-metacarpal-rings)
                     (mapcar (lambda (seg) (mapcar #'thumb-line-ring seg)) *thumb-phalanges*))
               (cons *thumb-cmc* (mapcar #'thumb-line-ring *thumb-joint-rings*))
               *thumb-pivots*
               '((thumb-cmc "cmc") (thumb-mcp "mcp") (thumb-ip "ip"))
               *thumb-segment-names*))

(defparameter *carpus*
  ;; (u width height start-angle [control]): the rings from the wrist's joint to the palm's
  ;; wrist face, hexagons turning from the wrist's (a vertex on each side) to the palm's
  ;; (a vertex on the back and on the palm side), each from the last.
  '((0.35 2.8 2.0 0) (0.7 2.75 1.9 10 t) (1.05 2.65 1.7 20) (1.4 2.5 1.45 30)))

(defun make-carpus (side)
  "The heel of SIDE's hand (the part SIDE-carpus), from the wrist's joint to the palm's
wrist face, glued straight onto the palm: the wrist's joint turns an end ring of it, and
its control plate holds the wrist's volume on the hand's side.  Its last ring stays out
of the wrist's joint region, so the palm moves rigidly with the hand."
  (skin (mapcar (lambda (r)
                  (hand-plate side (hand-carpus-points r) :control (fifth r)))
                *carpus*)
        :name (body-side-name side "carpus")))

(defun hand-carpus-points (spec)
  "The six hand points (u v w) of the carpus ring SPEC (u width height start-angle)."
  (let ((pts nil))
    (dotimes (k 6 (nreverse pts))
      (let ((th (* pi (/ (+ (fourth spec) (* 60 k)) 180))))
        (push (list (first spec)
                    (* (body-fatten (second spec) 6) (cos th))
                    (* (body-fatten (third spec) 6) (sin th)))
              pts)))))

(defvar *hand-cache* nil
  "The hands built lately, as ((key . hand) ...), newest first: MAKE-HAND builds a hand once
for each side, scale and set of tables and hands out copies.")

(defun hand-cache-key (side)
  "What a hand of SIDE depends on: the scales, and every table it is built from (compared
with EQUAL, so a number changed in a table builds the hand anew)."
  (list side *body-scale* *body-girth-scale* *body-morph* *palm* *palm-profile* *fingers* *finger-pivot-depths* *carpus*
        *thenar* *thumb-cmc* *thumb-line* *thumb-phalanges* *thumb-joint-rings* *thumb-pivots*
        *finger-joint-kinds* (hand-origin) *joint-table*))

(defun make-hand (side)
  "SIDE's hand (:right or :left), ready to glue beyond the wrist's joint at its face start
(see BUILD-HAND, which makes it): a copy of the one built for the same scales and tables,
so that building many figures builds each hand once."
  (unless (member side '(:right :left))
    (error "make-hand: SIDE must be :right or :left, got ~s" side))
  (let* ((key (hand-cache-key side))
         (hit (assoc key *hand-cache* :test #'equal)))
    (unless hit
      (setq hit (cons key (build-hand side)))
      (setq *hand-cache* (cons hit (subseq *hand-cache* 0 (min 7 (length *hand-cache*))))))
    ;; a copy: posing changes the solid it is given, and the cached one stays at rest
    (translate (cdr hit) 0 0 0)))

(defun build-hand (side)
  "SIDE's hand (:right or :left), ready to glue beyond the wrist's joint at its face start:
the palm (the part SIDE-hand) with its thenar (SIDE-thenar) and a thumb and four fingers of three segments each (the
parts SIDE-thumb-metacarpal, -proximal, -distal and SIDE-index-, -middle-, -ring-,
-little-proximal, -middle, -distal), through the joints SIDE-thumb-cmc, -mcp, -ip and
SIDE-index-mcp, -pip, -dip and so on for each finger.  The fingers' first joints are glued
onto the palm's knuckle faces, which glue resamples from quads to the finger's hexagons."
  (let ((hand (glue (make-carpus side) (make-palm side))))
    (dolist (f *fingers*)
      (setq hand (apply #'glue hand (append (finger-chain side f)
                                            (list :at (string-downcase (symbol-name (first f))))))))
    (apply #'glue hand (skin (mapcar (lambda (r) (hand-ring side r)) *thenar*)
                             :name (body-side-name side "thenar"))
           (append (thumb-chain side) (list :at "thumb")))))

(defun make-hand-alone (&optional (side :right))
  "SIDE's hand on a stub of forearm through the wrist's joint, as it hangs off the arm
of MAKE-BODY, for studying the hand: the parts forearm-stub (with a control plate for
the wrist), SIDE-hand and the digits."
  (let* ((sign (if (eq side :left) -1 1))
         (o (hand-origin))
         (spec (assoc 'wrist *arm-joints* :test #'string-equal)))
    (glue (skin (list (body-ring 6 (list (* sign (- (first o) 4)) (second o) (third o)) 3.0 2.2
                                 :normal (list sign 0 0))
                      (body-ring 6 (list (* sign (- (first o) 3)) (second o) (third o)) 2.9 2.1
                                 :normal (list sign 0 0) :control t)
                      (body-ring 6 (list (* sign (- (first o) 1.9)) (second o) (third o)) 2.8 2.0
                                 :normal (list sign 0 0)))
                :name "forearm-stub")
          (make-joint 'wrist side
                      (body-ring 6 (list (* sign (first o)) (second o) (third o))
                                 (third spec) (fourth spec) :normal (list sign 0 0))
                      (list (* sign (first o)) (second o) (third o)))
          (make-hand side))))
