#!/bin/sh
# The viewer's server under bad clients and its refusals (tests/view/server_test.py).
# Skipped, and said so, without python3.
DESSIN=${1:-./dessin}
if ! command -v python3 >/dev/null 2>&1; then
    echo "SKIP view server tests: python3 is not installed"
    exit 0
fi
exec python3 "$(dirname "$0")/../view/server_test.py" "$DESSIN"
