#!/usr/bin/env bash
# The paddle transfer-function study (docs/validation/transfer.md): Biesel sweep over kd 0.5-2.5 and the
# second-order check, on cases/transfer_flat.toml (or SCENE), then the report lines of both.
# usage: bench/transfer.sh [BUILD_DIR] [OUT_DIR] [--set key=value ...]
# Long at dx = 0.025 with the case's numerics (h = 2 dx, extrapolated wall, density diffusion): the
# sweep's five periods (with --max-steepness 0.032) took 67 min as 1-thread runs beside another run; the
# second-harmonic pair 12.5 min on 2 cores.
# The acceptance sweep (small steepness, 8 particles per height) is hours on 2 cores: pass
#   --max-steepness 0.032 --per-height 8
# after the directories (applied to both runs). Interrupted (Ctrl-C, or a killed process), the same command
# with --resume goes on: each period from its checkpoint (written every 10 min of wall time), finished ones
# analysed again.
set -euo pipefail
build=${1:-build}
out=${2:-out/transfer_bench}
shift 2 2>/dev/null || true
here=$(cd "$(dirname "$0")/.." && pwd)
scene=$here/cases/transfer_flat.toml
mkdir -p "$out"
"$build/sphflume" transfer "$scene" --kd 0.5:2.5:5 --out "$out/sweep" "$@" 2> "$out/sweep.log" | tee "$out/sweep.txt"
# kd = 0.7 at d = 0.5 m: T = 2.18 s, H = 0.08 m, Ursell number H L^2 / d^3 = 12.9 (> 10)
"$build/sphflume" transfer "$scene" --kd 0.7:0.7:1 --second-harmonic --out "$out/second" "$@" 2> "$out/second.log" \
  | tee "$out/second.txt"
