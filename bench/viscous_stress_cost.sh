#!/usr/bin/env bash
# The run-time cost of the SPS stress (viscosity.smagorinsky) on the regular-slope preset: ROUNDS interleaved
# pairs of runs to END seconds, without and with it, and the ratio of their particle-steps/s per round (the
# machine is shared and noisy: compare within a round). About 2 x END x 10 s per round on 2 cores.
# usage: bench/viscous_stress_cost.sh [BUILD_DIR] [END] [ROUNDS] [extra --set ...]
set -euo pipefail
build=${1:-build}
end=${2:-3}
rounds=${3:-3}
shift 3 2>/dev/null || true
here=$(cd "$(dirname "$0")/.." && pwd)
out=$(mktemp -d)
rate() { /usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['particle_steps_per_second'])" "$1/run.json"; }
for r in $(seq 1 "$rounds"); do
  short=(--set time.end="$end" --set output.interval="$end" --set gauges.analysis_start=0 --set gauges.analysis_end="$end")
  "$build/sphflume" run "$here/cases/regular_slope.toml" "${short[@]}" --out "$out/off" > "$out/off.log" 2>&1 ||
    { cat "$out/off.log"; exit 1; }
  "$build/sphflume" run "$here/cases/regular_slope.toml" "${short[@]}" --set viscosity.smagorinsky=0.12 "$@" \
    --out "$out/on" > "$out/on.log" 2>&1 || { cat "$out/on.log"; exit 1; }
  off=$(rate "$out/off"); on=$(rate "$out/on")
  /usr/bin/python3 -c "import sys; a, b = map(float, sys.argv[1:]); print(f'round $r: {a:.3e} without, {b:.3e} with the SPS stress: ratio {b / a:.3f}')" "$off" "$on"
done
rm -rf "$out"
