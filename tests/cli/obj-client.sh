#!/bin/sh
# A written body as a real OBJ client reads it: assimp (Debian's assimp-utils) finds one mesh
# per part, named after the part, with every face. Without assimp the test says so and
# counts as skipped (no PASS line). Usage: sh tests/cli/obj-client.sh DESSIN
D=${1:-./dessin}
case $D in /*) ;; *) D=$(pwd)/$D ;; esac
if ! command -v assimp > /dev/null 2>&1; then
    echo "SKIP obj-client: assimp is missing (apt-get install -y assimp-utils)"
    exit 0
fi
t=${TMPDIR:-/tmp}/dessin-obj-client.$$
mkdir -p "$t"
trap 'rm -rf "$t"' EXIT INT TERM

check() {   # name, expected, actual
    if [ "$2" = "$3" ]; then echo "PASS $1"
    else printf 'FAIL %s: expected [%s], got [%s]\n' "$1" "$2" "$3"; fi
}

"$D" -e '(require "body")' -e "(write-obj (subdivide (make-body) 1) \"$t/body.obj\" :normals t)" > /dev/null
assimp info "$t/body.obj" > "$t/info.txt" 2>&1
check "assimp reads the body" 0 $?
check "assimp: one mesh per part" 61 "$(sed -n 's/^Meshes: *\([0-9]*\).*/\1/p' "$t/info.txt" | head -n 1)"
names=$(sed -n '/^Meshes:/,/^$/p' "$t/info.txt" | sed -n 's/^ *[0-9][0-9]* (\([^)]*\)): .*/\1/p' | tr '\n' ' ')
check "assimp: the meshes are the parts, in order" \
    "chest right-upper-arm right-forearm right-carpus right-hand right-index-knuckle right-index-proximal right-index-middle right-index-distal right-middle-knuckle right-middle-proximal right-middle-middle right-middle-distal right-ring-knuckle right-ring-proximal right-ring-middle right-ring-distal right-little-knuckle right-little-proximal right-little-middle right-little-distal right-thenar right-thumb-metacarpal right-thumb-proximal right-thumb-distal left-upper-arm left-forearm left-carpus left-hand left-index-knuckle left-index-proximal left-index-middle left-index-distal left-middle-knuckle left-middle-proximal left-middle-middle left-middle-distal left-ring-knuckle left-ring-proximal left-ring-middle left-ring-distal left-little-knuckle left-little-proximal left-little-middle left-little-distal left-thenar left-thumb-metacarpal left-thumb-proximal left-thumb-distal neck head right-ear left-ear abdomen pelvis right-thigh right-shank right-foot left-thigh left-shank left-foot " \
    "$names"
# every quad or pentagon is triangulated by assimp: count our faces' triangles
tri=$(awk '/^f / { n += NF - 3 } END { print n }' "$t/body.obj")
check "assimp: every face (as triangles)" "$tri" "$(sed -n 's/^Faces: *\([0-9]*\).*/\1/p' "$t/info.txt" | head -n 1)"
