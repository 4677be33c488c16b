#!/bin/sh
# The live viewer's page in headless Chromium (tests/view/browser_test.py): no console error,
# the solid drawn, a second show, a click that picks as PICK does, a slider that poses.
# Skipped, and said so, without python3 or chromium.
DESSIN=${1:-./dessin}
if ! command -v python3 >/dev/null 2>&1; then
    echo "SKIP view browser tests: python3 is not installed"
    exit 0
fi
exec python3 "$(dirname "$0")/../view/browser_test.py" "$DESSIN"
