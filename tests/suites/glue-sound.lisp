;;; Glue refuses nonsense or makes it sound: gluing onto a posed solid, a part skinned the
;;; other way, a solid glued to itself, :control that is not T or NIL, the names of the free
;;; ends after several chains, the warning for a joint no control plate serves, and
;;; JOINT-INFO.

(defun hexz (z &key control (radius 1.0))
  (regular-plate 6 radius :center (list 0 0 z) :control control))

(defun tube (name &rest zs)
  "A part skinned through hexagons at the heights ZS, in that order."
  (skin (mapcar #'hexz zs) :name name))

(defun hand-on (arm)
  "ARM with a wrist and a hand (no control plate: the wrist's warning is set aside)."
  (let ((*error-output* (make-string-output-stream)))
    (glue arm (null-solid (hexz 7) :name "wrist") (tube "hand" 8 9))))

(defun arm ()
  "upper (z 0..2) -- elbow (z 3) -- fore (z 4..6), a control plate on each side."
  (glue (skin (list (hexz 0) (hexz 1 :control t) (hexz 2)) :name "upper")
        (null-solid (hexz 3) :name "elbow")
        (skin (list (hexz 4) (hexz 5 :control t) (hexz 6)) :name "fore")))

(defun message-of (thunk)
  (handler-case (progn (funcall thunk) nil)
    (error (e) (format nil "~a" e))))

(defun max-difference (a b)
  "The largest coordinate difference between two lists of points."
  (let ((m 0))
    (mapc (lambda (p q) (mapc (lambda (x y) (setq m (max m (abs (- x y))))) p q)) a b)
    m))

(defun stderr-of (thunk)
  "What THUNK prints on *error-output*."
  (let ((*error-output* (make-string-output-stream)))
    (funcall thunk)
    (get-output-stream-string *error-output*)))

(defmacro quiet (&body body)
  "BODY with what it prints on *error-output* (the warnings of joints without control
plates) set aside."
  `(let ((*error-output* (make-string-output-stream))) ,@body))

(defun count-of (part whole)
  (do ((n 0 (1+ n)) (at (search part whole) (search part whole :start2 (1+ at))))
      ((null at) n)))

;;; ---- posed solids -------------------------------------------------------------------

(deftest glue-onto-a-posed-solid-follows-the-pose ()
  ;; the elbow bent first, then wrist and hand glued on, is the same solid as the whole arm
  ;; glued at rest and bent after
  (let ((bent (arm)))
    (rotate-joint bent "elbow" :x 90)
    (let* ((late (hand-on bent))
           (early (hand-on (arm))))
      (rotate-joint early "elbow" :x 90)
      (is-equal (solid-vertex-count early) (solid-vertex-count late))
      (is (< (max-difference (solid-vertices early) (solid-vertices late)) 1d-9))
      (is-near 90 (joint-angle late "elbow" :x) 1d-12)
      ;; the hand went round with the forearm: nowhere near its rest heights 8..9
      (let ((top (third (second (solid-bounds late)))))
        (is (< top 7.5)))
      ;; and back at rest it is where it was made
      (reset-pose late)
      (is-near 9 (third (second (solid-bounds late))) 1d-9))))

(deftest glue-of-posed-solids-keeps-the-inputs ()
  (let ((bent (arm)))
    (rotate-joint bent "elbow" :x 45)
    (let ((before (solid-vertices bent)))
      (hand-on bent)
      (is-equal before (solid-vertices bent))
      (is-near 45 (joint-angle bent "elbow" :x) 1d-12))))

;;; ---- which way a part runs ----------------------------------------------------------

(deftest a-part-skinned-the-other-way-is-turned ()
  ;; B's plates run down from z 5 to 3, above A (z 0..2): its "start" faces away from A
  (let* ((a (tube "a" 0 1 2))
         (turned (glue a (tube "b" 5 4 3)))
         (straight (glue a (tube "b" 3 4 5))))
    (is-equal 2 (solid-euler turned))
    (is-near (solid-volume straight) (solid-volume turned) 1d-9)
    (is (> (solid-volume turned) 0))
    ;; the band joins z 2 to z 3: the solid reaches from 0 to 5 and no further
    (is-near 0 (third (first (solid-bounds turned))) 1d-12)
    (is-near 5 (third (second (solid-bounds turned))) 1d-12)
    ;; the free end is the far one, at z 5
    (is-equal '("start" "end") (solid-face-names turned))))

(deftest the-first-solid-skinned-the-other-way-is-turned ()
  ;; A runs down from z 2 to 0 and B sits above it: A's start (z 2) is the face to glue
  (let ((g (glue (tube "a" 2 1 0) (tube "b" 3 4 5)))
        (straight (glue (tube "a" 0 1 2) (tube "b" 3 4 5))))
    (is-near (solid-volume straight) (solid-volume g) 1d-9)
    (is-near 0 (third (first (solid-bounds g))) 1d-12)))

(deftest a-part-that-cannot-meet-the-face-is-refused ()
  ;; B lies below A but is glued to A's end (z 2): the band would cross A
  (let ((msg (message-of (lambda () (glue (tube "a" 0 1 2) (tube "b" -1 -2 -3) :at "end")))))
    (is (stringp msg))
    (is (search "GLUE: " msg))
    (is (search "inside out" msg)))
  (signals geometry-error (glue (tube "a" 0 1 2) (tube "b" -1 -2 -3) :at "end"))
  ;; glued at A's start (z 0, facing down) it is sound
  (is-equal 2 (solid-euler (glue (tube "a" 0 1 2) (tube "b" -1 -2 -3) :at "start"))))

(deftest a-solid-is-not-glued-to-itself ()
  (let ((a (tube "a" 0 1 2)) (j (null-solid (hexz 3) :name "j")))
    (signals geometry-error (glue a a))
    (is-equal "GLUE: solid 2 is solid 1 again: a solid cannot be glued to itself"
              (message-of (lambda () (glue a a))))
    (is (search "solid 3 is solid 1" (message-of (lambda () (glue a j a)))))
    (is (search "solid 3 is solid 2" (message-of (lambda () (glue a j j)))))
    ;; two equal solids that are not the same object glue
    (is-equal 2 (solid-euler (quiet (glue a j (tube "b" 4 5 6)))))))

(deftest control-takes-only-t-or-nil ()
  (signals type-error (regular-plate 6 1.0 :control 5))
  (signals type-error (regular-plate 6 1.0 :control :yes))
  (signals type-error (plate '((0 0 0) (1 0 0) (0 1 0)) :control "t"))
  (is (search "CONTROL" (message-of (lambda () (regular-plate 6 1.0 :control 0)))))
  (is-equal t (plate-control-p (regular-plate 6 1.0 :control t)))
  (is-equal nil (plate-control-p (regular-plate 6 1.0 :control nil)))
  (is-equal t (plate-control-p (plate '((0 0 0) (1 0 0) (0 1 0)) :control t)))
  (is-equal nil (plate-control-p (plate '((0 0 0) (1 0 0) (0 1 0))))))

;;; ---- names of the free ends ---------------------------------------------------------

(deftest every-free-end-keeps-a-name-of-its-own ()
  ;; a trunk with a chain glued at each end: the first chain's "end" is not lost
  (let* ((trunk (tube "trunk" 0 2))
         (one (quiet (glue trunk (null-solid (hexz 3) :name "j1") (tube "arm1" 4 5))))
         (two (quiet (glue one (null-solid (hexz -1) :name "j2") (tube "arm2" -2 -3) :at "start"))))
    (is-equal '("start" "end") (solid-face-names one))
    (is-equal '("arm1-end" "end") (solid-face-names two))
    ;; each is a face of its own, and the renamed one can be glued onto; the chain glued
    ;; there takes "end", and the free end that had it is named after its part
    (let ((three (quiet (glue two (null-solid (hexz 6) :name "j3") (tube "tip" 7 8) :at "arm1-end"))))
      (is-equal 2 (solid-euler three))
      (is-equal '("arm2-end" "end") (solid-face-names three))
      (is-near 8 (third (second (solid-bounds three))) 1d-12)
      (is-equal '("j1" "j2" "j3") (solid-joints three))))
  ;; the whole figure: every fingertip, both feet and the head keep names of their own
  (require "body")
  (let ((names (solid-face-names (make-body))))
    (dolist (n '("right-index-distal-end" "right-thumb-distal-end" "left-little-distal-end"
                 "left-thumb-distal-end" "head-end" "right-foot-end" "end"))
      (is (member n names :test #'string=)))
    (is-equal (length names) (length (remove-duplicates names :test #'string-equal)))))

;;; ---- joints no control plate serves -------------------------------------------------

(deftest a-joint-without-control-plates-warns-once ()
  (let* ((out (stderr-of (lambda ()
                           (glue (tube "a" 0 1) (null-solid (hexz 1.5) :name "thumb-mcp")
                                 (tube "b" 2 3))))))
    (is-equal 1 (count-of "WARNING: joint thumb-mcp keeps no volume: no control plate serves it" out)))
  ;; a joint with control plates on both sides is silent
  (is-equal "" (stderr-of #'arm))
  ;; posing the joint later does not warn again
  (let ((s nil))
    (stderr-of (lambda () (setq s (glue (tube "a" 0 1) (null-solid (hexz 1.5) :name "k")
                                         (tube "b" 2 3)))))
    (is-equal "" (stderr-of (lambda () (rotate-joint s "k" :x 20)))))
  ;; the warning is a warning: a handler may take it
  (is (typep (handler-case (quiet (glue (tube "a" 0 1) (null-solid (hexz 1.5) :name "m") (tube "b" 2 3)))
               (warning (w) w))
             'warning)))

(deftest joint-info-tells-what-the-solid-knows ()
  (let* ((s (glue (skin (list (hexz 0) (hexz 1 :control t) (hexz 2)) :name "upper")
                  (null-solid (hexz 3) :name "elbow" :pivot '(0 0.5 3) :coefficient 0.4
                              :axes '(:x :z) :limits '((:x -10 120)))
                  (skin (list (hexz 4) (hexz 5 :control t) (hexz 6)) :name "fore")))
         (info (joint-info s "elbow")))
    (is-equal "elbow" (getf info :name))
    (is-equal '(0.0 0.5 3.0) (getf info :pivot))
    (is-near 0.4 (getf info :coefficient) 1d-15)
    (is-equal '(:x :z) (getf info :axes))
    (is-equal '((:x -10.0 120.0)) (getf info :limits))
    (is-equal '(0.0 0.0 0.0) (getf info :angles))
    (is-equal 1.0 (getf info :muscle-scale))
    (is-equal '(0.0 0.0 0.0) (getf info :pivot-shift))
    (is-equal 2.5 (getf (joint-info (scale (null-solid (hexz 0) :muscle-scale 1.25) 2) 0) :muscle-scale))
    (is-equal "upper" (getf info :parent))
    (is-equal "fore" (getf info :child))
    ;; the region runs from the far end of the control plate below to the far end above
    (is-equal '(("upper" 0) ("fore" 2))
              (mapcar (lambda (r) (list (first r) (second r))) (getf info :region-rings)))
    (is-near 0 (third (third (first (getf info :region-rings)))) 1d-12)
    (is-near 6 (third (third (second (getf info :region-rings)))) 1d-12)
    (is-equal '(("upper" 1) ("fore" 1))
              (mapcar (lambda (r) (list (first r) (second r))) (getf info :control-plates)))
    ;; by index too, and the angles follow the pose
    (rotate-joint s 0 :x 30)
    (is-equal '(30.0 0.0 0.0) (getf (joint-info s 0) :angles))
    ;; a joint without control plates says so; a lone null solid has no sides yet
    (let ((bare (stderr-of (lambda ()
                             (setq s (glue (tube "a" 0 1) (null-solid (hexz 1.5) :name "k")
                                           (tube "b" 2 3)))))))
      (is (search "keeps no volume" bare))
      (is-equal nil (getf (joint-info s "k") :control-plates))
      (is-equal 2 (length (getf (joint-info s "k") :region-rings))))
    (let ((lone (joint-info (null-solid (hexz 0) :name "lone") "lone")))
      (is-equal nil (getf lone :parent))
      (is-equal nil (getf lone :region-rings))
      (is-equal '(:x :y :z) (getf lone :axes))
      (is-equal nil (getf lone :limits)))
    (is (search "(joints: k)" (message-of (lambda () (joint-info s "elbo")))))
    (signals type-error (joint-info 5 "k"))))
