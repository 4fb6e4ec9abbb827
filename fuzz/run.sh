#!/usr/bin/env bash
# Fuzz every target for SECONDS each (default 600; 0 builds them and stops) with libFuzzer, ASan and UBSan:
#   fuzz/run.sh [SECONDS] [BUILD_DIR] [TARGET...]   (needs clang and libomp-dev: apt-get install clang libomp-dev)
# Each target starts from its seeds (the shipped cases for the scene reader, fuzz/corpus/ for the files, a
# written checkpoint for the checkpoint reader) and keeps its growing corpus in BUILD_DIR/fuzz_corpus/. An
# input that crashes, hangs (10 s), leaks, runs out of memory (2 GB) or throws anything but sphflume's own
# errors is written to BUILD_DIR/fuzz_findings/<target>/; put it in fuzz/regressions/<target>/ with the fix.
set -euo pipefail
seconds=${1:-600}
root=$(cd "$(dirname "$0")/.." && pwd)
build=${2:-$root/build-fuzz}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
      -DSPHFLUME_FUZZ=ON -DSPHFLUME_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" -j2 --target scene_fuzz record_fuzz motion_fuzz checkpoint_fuzz checkpoint_seed
[ "$seconds" -gt 0 ] || exit 0
targets=("${@:3}")
[ ${#targets[@]} -gt 0 ] || targets=(scene record motion checkpoint)
for t in scene record motion checkpoint; do mkdir -p "$build/fuzz_corpus/$t" "$build/fuzz_findings/$t"; done
for c in "$root"/cases/*.toml; do
  case $(basename "$c") in irregular_test*|boers_1c*) ;;  # seconds per load (a long second-order inversion)
  *) cp "$c" "$build/fuzz_corpus/scene/";; esac
done
cp "$root"/fuzz/corpus/record/* "$build/fuzz_corpus/record/"
cp "$root"/fuzz/corpus/motion/* "$build/fuzz_corpus/motion/"
"$build/fuzz/checkpoint_seed" "$build/fuzz_corpus/checkpoint/seed.h5"
# allocator_may_return_null: a huge malloc returns NULL as it does outside ASan (HDF5 reading a damaged
# header asks for one and reports the failure); a std::vector of sphflume's that size is still bad_alloc, a finding
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1 LSAN_OPTIONS=suppressions=$root/fuzz/lsan.supp
for t in "${targets[@]}"; do
  echo "== $t: $seconds s"
  # the scene reader resolves a scene's data files against cases/, as the shipped cases name them
  (cd "$root/cases" && "$build/fuzz/${t}_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -max_len=16384 -print_final_stats=1 -artifact_prefix="$build/fuzz_findings/$t/" \
      "$build/fuzz_corpus/$t" 2>&1 | grep -E "^#[0-9]+[[:space:]]+(DONE|INITED)|^stat::(number_of_executed_units|peak_rss)|ERROR|SUMMARY|unexpected" || true)
  echo "findings: $(ls "$build/fuzz_findings/$t" | wc -l)"
done
