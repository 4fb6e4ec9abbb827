#!/bin/bash
# The stability suite (tests/stability): every case run and judged, then the verdict table of
# docs/stability.md. usage: bench/stability_suite.sh [BUILD_DIR]   (about 20 minutes on 2 cores)
set -u
build=${1:-build}
(cd "$build" && ctest -R "^stability[.]" --output-on-failure)
rc=$?
/usr/bin/python3 "$(dirname "$0")/../tools/stability_table.py" "$build/tests/stability"
exit $rc
