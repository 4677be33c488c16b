#!/bin/sh
# dessin --watch (tests/view/watch_test.py): reruns on every change of the script or a file it
# loaded, the error banner over the last good model, Ctrl-C. The page's part is skipped
# without chromium; the whole test without python3, and it says so.
DESSIN=${1:-./dessin}
if ! command -v python3 >/dev/null 2>&1; then
    echo "SKIP view watch tests: python3 is not installed"
    exit 0
fi
exec python3 "$(dirname "$0")/../view/watch_test.py" "$DESSIN"
