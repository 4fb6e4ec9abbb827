#!/usr/bin/env bash
# The regular-wave slope cases (the paper's Tests 1-3 and sphflume's preset), each to 25 s, then wave height
# along the flume against linear shoaling theory. Long: about 10 minutes per case on 2 cores.
# usage: bench/regular_slope.sh [BUILD_DIR] [OUT_DIR] [case ...]
set -euo pipefail
build=${1:-build}
out=${2:-out/regular_slope_bench}
shift 2 2>/dev/null || true
cases=("$@")
[ ${#cases[@]} -gt 0 ] || cases=(regular_slope_test1 regular_slope_test2 regular_slope_test3 regular_slope)
here=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
for c in "${cases[@]}"; do
  "$build/sphflume" run "$here/cases/$c.toml" --out "$out/$c" --set output.interval=5.0 > "$out/$c.log" 2>&1 || true
  tail -8 "$out/$c.log" | grep -v '^t = '
done
# Depths at the sections as the paper gives them (docs/cases.md); H_0 = 0.11 m at the paddle, T = 2 s.
/usr/bin/python3 "$here/tools/shoaling_report.py" --period 2 --depth0 0.7 --height0 0.11 \
  --depths s76=0.7,s55=0.31,s49=0.165,s47=0.113,s45=0.085 "${cases[@]/#/$out/}" | tee "$out/report.md"
