#!/usr/bin/env bash
# Strong scaling of a run shared among MPI ranks on this machine (bench/mpi_scaling.cpp: the still regular-slope
# tank with the preset's numerics), one configuration after another: 1 rank x 1 thread, 1 x 2, 2 x 1, and 2 x 1
# with the half step's halo refresh waited for before any pair (no overlap), three rounds. Prints each run's
# JSON line, then from the best of each the speed-ups over 1 x 1, the parallel efficiency of 2 ranks and what
# the overlap gains. --bind-to none:
# OpenMPI binds each rank to one core by default, which would put the 1 x 2 run's two threads on one core.
# Usage: bench/mpi_scaling.sh BUILD_DIR [dx] [steps]   (BUILD_DIR configured with -DSPHFLUME_MPI=ON)
set -euo pipefail
build=${1:?usage: bench/mpi_scaling.sh BUILD_DIR [dx] [steps]}
dx=${2:-0.006}
steps=${3:-100}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
run() { OMP_NUM_THREADS=$2 mpiexec -n "$1" --oversubscribe --bind-to none -x OMP_NUM_THREADS "$build/bench/mpi_scaling" "$dx" "$steps" "${3:-1}"; }
# three rounds, the configurations interleaved, the best of each: this shared machine's speed wanders
rounds=()
for round in 1 2 3; do
  for cfg in "1 1" "1 2" "2 1" "2 1 0"; do
    line=$(run $cfg); echo "$line"; rounds+=("$line")
  done
done
/usr/bin/python3 - "${rounds[@]}" <<'PY'
import json, sys
best = {}
for s in sys.argv[1:]:
    r = json.loads(s)
    key = (r["ranks"], r["threads"], r["overlap"])
    best[key] = max(best.get(key, 0.0), r["particle_steps_per_second"])
one, threads, ranks, waited = best[(1, 1, True)], best[(1, 2, True)], best[(2, 1, True)], best[(2, 1, False)]
print(json.dumps({"best_particle_steps_per_second": {"1x1": one, "1x2": threads, "2x1": ranks, "2x1_no_overlap": waited},
                  "speedup_1x2": threads / one, "speedup_2x1": ranks / one, "efficiency_2_ranks": ranks / one / 2,
                  "efficiency_2_ranks_no_overlap": waited / one / 2, "overlap_gain": ranks / waited,
                  "ranks_over_threads": ranks / threads}))
PY
