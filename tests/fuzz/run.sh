#!/bin/sh
# Runs one libFuzzer target of `make fuzz` for SECONDS (default 300), one job, its corpus
# kept in build-fuzz/corpus/TARGET and findings written to build-fuzz/findings/.
# Seeds: the conformance cases, the Lisp suites and tests/fuzz/seeds-eval (eval), the mesh
# files of tests/fuzz/seeds (files), the requests of tests/fuzz/seeds-http (http), nothing
# (geom). The targets work in a scratch folder, so every path is absolute.
#   sh tests/fuzz/run.sh eval|files|geom|http [SECONDS] [more libFuzzer options, e.g. -fork=1]
set -e
cd "$(dirname "$0")/../.."
root=$(pwd)
target=${1:?usage: run.sh eval|files|geom|http [SECONDS]}
secs=${2:-300}
[ $# -ge 2 ] && shift 2 || shift $#
bin=$root/build-fuzz/fuzz-$target
[ -x "$bin" ] || { echo "run.sh: $bin is missing: run make fuzz first"; exit 1; }
mkdir -p "$root/build-fuzz/corpus/$target" "$root/build-fuzz/findings"
seeds=
case $target in
    eval) seeds="$root/tests/conformance $root/tests/suites $root/tests/fuzz/seeds-eval" ;;
    files) seeds="$root/tests/fuzz/seeds" ;;
    http) seeds="$root/tests/fuzz/seeds-http" ;;
esac
ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0} exec "$bin" -max_total_time="$secs" -max_len=4096 -timeout=20 -rss_limit_mb=2048 -detect_leaks=0 \
    -artifact_prefix="$root/build-fuzz/findings/$target-" "$@" \
    "$root/build-fuzz/corpus/$target" $seeds
