#!/bin/sh
# Pictures keep their pixels: the body, an arm and their subdivisions drawn with most of
# render's options (views, flat and smooth, wireframe and overlay, part colours, a colour
# function, orthographic, a camera close enough to clip at the near plane, 1 to 4 samples,
# a frame), written as PPM (the pixels themselves) and compared with the checksums of the
# same pictures recorded before the rasterizer was made faster; the SVG and pick too, and
# a PNG's bytes at the compression level that was the only one. The pictures are of the
# library's body and arm: when their shapes change, the checksums are recorded again from a
# build of the previous rasterizer drawing the new shapes (the last time: the head with a
# face and ears, lisp/face.lisp, and the hands and feet, lisp/hand.lisp and foot.lisp, drawn by
# the same rasterizer as before).
# Usage: sh tests/cli/pictures.sh DESSIN
D=${1:-./dessin}
case $D in /*) ;; *) D=$(pwd)/$D ;; esac
t=${TMPDIR:-/tmp}/dessin-cli-pictures.$$
mkdir -p "$t"
trap 'rm -rf "$t"' EXIT INT TERM

check() {   # name, expected, actual
    if [ "$2" = "$3" ]; then echo "PASS $1"
    else printf 'FAIL %s: expected [%s], got [%s]\n' "$1" "$2" "$3"; fi
}

cat > "$t/pics.lisp" <<'LISP'
(require "body")
(defun out (name) (format nil "~a/~a" (first *args*) name))
(let* ((body (make-body))
       (arm (make-arm)))
  (pose body '(("right-shoulder" :y 82) ("left-shoulder" :y -82) ("right-elbow" :z 20)
               ("neck" :z 10) ("right-hip" :x 22) ("right-knee" :x -40)))
  (rotate-joint arm "right-elbow" :y -60)
  (let ((b1 (subdivide body 1)) (b2 (subdivide body 2)) (b3 (subdivide body 3))
        (a2 (subdivide arm 2)))
    (render b3 (out "b3-front.ppm") :width 512 :height 512)
    (render b3 (out "b3-tq.ppm") :width 400 :height 300 :view :three-quarter :samples 1)
    (render b2 (out "b2-parts.ppm") :width 320 :height 480 :view :right :color :parts
            :overlay body)
    (render b1 (out "b1-flat.ppm") :width 300 :height 200 :view :top :shading :flat
            :wireframe t :samples 1)
    (render b2 (out "b2-ortho.ppm") :width 256 :height 256 :fov 0 :samples 3
            :background '(0.2 0.3 0.4)
            :color (lambda (name) (if (search "arm" name) '(0.9 0.2 0.2) nil)))
    (render b2 (out "b2-near.ppm") :width 200 :height 200 :distance 0.4 :azimuth 20
            :elevation 10)
    (render b2 (out "b2-s4.ppm") :width 64 :height 48 :samples 4 :azimuth -135 :elevation -30
            :color '(0.3 0.8 0.5))
    (render body (out "b0-list.ppm") :width 240 :height 240 :color '((1 0 0) (0 1 0) (0 0 1))
            :wireframe t :fov 60)
    (render a2 (out "a2-frame.ppm") :width 300 :height 300 :frame (let ((b (solid-bounds arm))) (list (mapcar (lambda (x) (- x 5)) (first b)) (mapcar (lambda (x) (+ x 30)) (second b))))
            :overlay arm)
    (let ((*png-level* 4)) (render a2 (out "a2.png") :width 200 :height 150))
    (write-svg body (out "b0.svg") :width 300 :height 300 :hidden t :view :three-quarter)
    (format t "pick ~a ~a ~a~%" (pick body 150 100 :width 300 :height 300)
            (pick b2 200 300 :view :right :width 400 :height 600)
            (pick arm 10 10 :width 300 :height 300))))
LISP
out=$(cd "$(dirname "$0")/../.." && "$D" "$t/pics.lisp" "$t" 2>&1)
check "pick on the body, a subdivision and an arm" "pick 27 442 399" "$out"
sum() { if [ -f "$t/$1" ]; then cksum < "$t/$1" | tr -s ' ' ' '; else echo missing; fi; }
check "level-3 body, front, 512x512" "3720152179 786447" "$(sum b3-front.ppm)"
check "level-3 body, three-quarter, 1 sample" "3048281363 360015" "$(sum b3-tq.ppm)"
check "level-2 body, right, part palette, overlay" "90337453 460815" "$(sum b2-parts.ppm)"
check "level-1 body, top, flat, wireframe" "953944428 180015" "$(sum b1-flat.ppm)"
check "level-2 body, orthographic, 3x3 samples, colour function" "47389659 196623" "$(sum b2-ortho.ppm)"
check "level-2 body, camera at the near plane" "3032533826 120015" "$(sum b2-near.ppm)"
check "level-2 body, 4x4 samples, from below" "220678595 9229" "$(sum b2-s4.ppm)"
check "control body, colour list, wireframe, fov 60" "3455202013 172815" "$(sum b0-list.ppm)"
check "level-2 arm, framed, overlay" "575379077 270015" "$(sum a2-frame.ppm)"
check "control body as SVG, hidden lines" "140281818 259404" "$(sum b0.svg)"
# the PNG file's bytes at level 4 (the encoder's only level before levels were added)
check "level-2 arm as PNG at *png-level* 4: the same bytes as before" "1401980790 7993" "$(sum a2.png)"
