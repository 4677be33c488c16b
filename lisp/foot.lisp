;;; foot.lisp -- the figure's feet (loaded by body.lisp): one part from the heel to the
;;; tips of the toes, skinned through octagons that turn from horizontal under the ankle to
;;; vertical planes facing forward: the heel's, the arch's (a control plate, so the ankle's
;;; joint keeps its volume; its inner lower corner lifted off the floor), the ball's, and
;;; two of the block of toes, turned so that the toes' front slants back from the big toe
;;; to the little one.
;;;
;;; Numbers are the right foot's, in figure centimetres; the left is its mirror image.

(defparameter *foot*
  ;; (x y z tilt width length power control slant arch): the plate's centre, TILT 0
  ;; horizontal and 90 facing +y, WIDTH the semi-axis along x, LENGTH along the plate's
  ;; other axis (forward, or up once it faces forward), POWER the superellipse's (2 an
  ;; ellipse, larger boxier), SLANT degrees the plate turns about z (its inner side
  ;; forward), ARCH how far its inner lower corner lifts.  The heel's plate reaches back to
  ;; about 0.33 of the foot behind the ankle; the ball is 10.2 wide; the big toe reaches
  ;; 27.1 from the back of the heel.
  '((5.2 -8.9 3.4 31 3.55 6.7 2 nil 0 0)
    (5.5 -1.3 2.9 45 4.4 3.6 2 t 0 1.7)
    (5.9 4.6 2.2 88 5.25 2.15 2.6 nil 0 0.3)
    (5.9 10.6 1.75 90 4.9 1.6 2.4 nil 8 0)
    (5.7 14.1 1.35 90 3.9 1.25 2.3 nil 14 0)))

(defun foot-unit (v)
  (let ((len (sqrt (reduce #'+ (mapcar (lambda (a) (* a a)) v)))))
    (mapcar (lambda (a) (/ a len)) v)))

(defun foot-ring-points (spec)
  "The eight points of the right foot's plate SPEC (see *FOOT*), figure centimetres."
  (destructuring-bind (x y z tilt width length power control slant arch) spec
    (declare (ignore control))
    (let* ((a (* pi (/ tilt 180)))
           (s (* pi (/ slant 180)))
           ;; the plate's normal: forward and down by the tilt, turned outward about z by the
           ;; slant (so the plate's outer side lies back)
           (n (list (* (sin a) (sin s)) (* (sin a) (cos s)) (- (cos a))))
           ;; across the foot (outward), and along the plate (forward, or up)
           (u (foot-unit (list (cos s) (- (sin s)) 0)))
           (v (body-cross u n))
           (ra (body-fatten width 8))
           (rb (body-fatten length 8))
           (pts nil))
      (dotimes (k 8 (nreverse pts))
        (let* ((th (* pi (/ (* 45 k) 180)))
               (cu (* ra (body-super (cos th) power)))
               (cv (* rb (body-super (sin th) power))))
          ;; the inner lower corner (inward and below, at 225 degrees) lifts by ARCH
          (when (= k 5)
            (setq cv (+ cv arch)))
          (push (mapcar (lambda (c e1 e2) (+ c (* cu e1) (* cv e2))) (list x y z) u v) pts))))))

(defun foot-ring (spec side)
  "The plate of SIDE's foot for SPEC: the right foot's points, or their mirror image in
the plane x = 0 for the left (reversed, to wind the same way about the foot).  Lengths
scale with *BODY-SCALE*; the breadth (about the plate's centre) and the height (above the
floor) also with BODY-LIMB-GIRTH (hand.lisp), so the sole stays on the floor."
  (let* ((g (body-limb-girth))
         (cx (first spec))
         (pts (mapcar (lambda (p)
                        (let ((x (+ cx (* g (- (first p) cx)))))
                          (body-point (if (eq side :left) (- x) x) (second p) (* g (third p)))))
                      (foot-ring-points spec))))
    (plate (if (eq side :left) (reverse pts) pts) :control (nth 7 spec))))

(defun make-foot (side)
  "SIDE's foot (:right or :left), the part SIDE-foot, ready to glue below the ankle's
joint: heel, arch, ball and the block of toes, through the plates of *FOOT*."
  (skin (mapcar (lambda (s) (foot-ring s side)) *foot*)
        :name (body-side-name side "foot")))
