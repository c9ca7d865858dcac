#!/usr/bin/env bash
# `ksobi games --backend mpi` under mpirun -np 3 (two worker ranks, one game each at a time)
# plays the same games as the thread backend: the per-game results agree but for wall times.
set -uo pipefail
ksobi=$1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
args=(games --games 3 --half-time 1 --seed 4 --quiet --json)
"$ksobi" "${args[@]}" --threads 2 > "$tmp/threads.json" || { echo "threads run failed"; exit 1; }
mpirun --oversubscribe -np 3 "$ksobi" "${args[@]}" --backend mpi > "$tmp/mpi.json" ||
  { echo "mpi run failed"; exit 1; }
python3 - "$tmp/threads.json" "$tmp/mpi.json" <<'P'
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
def strip(r):
    return {k: v for k, v in r.items() if k not in ("wall_s", "real_time_factor")}
ok = a["games"] == b["games"] == 3 and b["backend"].startswith("mpi") and \
    [strip(r) for r in a["per_game"]] == [strip(r) for r in b["per_game"]]
print("MPI GAMES OK" if ok else "MPI GAMES DIFFER: %s vs %s" % (a, b))
sys.exit(0 if ok else 1)
P
