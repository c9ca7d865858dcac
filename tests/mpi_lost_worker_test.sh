#!/usr/bin/env bash
# A lost MPI worker costs its job, not the run (issue 18), under mpirun -np 3: ksobi binary as
# $1, repo root as $2.
#  - a worker rank killed (SIGKILL) after the first checkpoint: Open MPI aborts the job,
#    `ksobi supervise` relaunches it, `optimize --or-resume` continues the run, and it ends as
#    the uninterrupted run (exit 0, the same best fitness and best.json);
#  - a worker rank stopped (SIGSTOP) after the first checkpoint: with --job-timeout 2 its job
#    goes to the other rank, the run ends as the uninterrupted one and the job ends (exit 0).
set -u
ksobi=$1
root=$2
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
tmp=$(mktemp -d)
victims=()
cleanup() {
  for p in "${victims[@]}"; do kill -KILL "$p" 2> /dev/null; done
  rm -rf "$tmp"
}
trap cleanup EXIT
fail=0
check() {  # check NAME CONDITION...
  local name=$1
  shift
  if "$@"; then echo "ok   $name"; else echo "FAIL $name"; fail=1; fi
}

mpi=(mpirun --oversubscribe -np 3 "$ksobi")
run=(optimize "$root/data/skills/kick_short_left.json" --backend mpi --population 6
  --generations 12 --sigma 0.3 --json)

# rank_pid PID RANK: the process of MPI rank RANK below PID (searched 6 levels deep)
rank_pid() {
  local todo=$1 next p c r d
  for d in 1 2 3 4 5 6; do
    next=""
    for p in $todo; do
      for c in $(pgrep -P "$p"); do
        r=$(tr '\0' '\n' < "/proc/$c/environ" 2> /dev/null | sed -n 's/^OMPI_COMM_WORLD_RANK=//p')
        if [ "$r" = "$2" ]; then echo "$c"; return; fi
        next="$next $c"
      done
    done
    todo=$next
  done
}

# wait_checkpoint DIR: up to 60 s for the run's first checkpoint
wait_checkpoint() {
  local i
  for i in $(seq 1 1200); do
    [ -s "$1/checkpoint.json" ] && return 0
    sleep 0.05
  done
  return 1
}

same_run() {  # same_run NAME: NAME's last JSON line and best.json are the uninterrupted run's
  python3 - "$tmp/whole.json" "$tmp/$1.json" <<'PY' && cmp -s "$tmp/whole/best.json" "$tmp/$1/best.json"
import json, sys
a = json.loads(open(sys.argv[1]).read().strip().splitlines()[-1])
b = json.loads(open(sys.argv[2]).read().strip().splitlines()[-1])
print("    best fitness: uninterrupted %r, this run %r" % (a["best_fitness"], b["best_fitness"]))
sys.exit(0 if a["best_fitness"] is not None and a["best_fitness"] == b["best_fitness"]
         and a["generations"] == b["generations"] == 12 and not b["interrupted"] else 1)
PY
}

timeout 180 "${mpi[@]}" "${run[@]}" --out "$tmp/whole" > "$tmp/whole.json" 2> "$tmp/whole.err"
check "the uninterrupted MPI run finishes" test $? -eq 0

# a killed worker: the supervisor relaunches the job, which resumes the run
timeout 240 "$ksobi" supervise --backoff 0.5 -- "${mpi[@]}" "${run[@]}" --out "$tmp/killed" \
  --or-resume > "$tmp/killed.json" 2> "$tmp/killed.err" &
sup=$!
wait_checkpoint "$tmp/killed"
w=$(rank_pid $sup 1)
check "a worker rank of the supervised job is found" test -n "$w"
[ -n "$w" ] && kill -KILL "$w"
wait $sup
code=$?
check "supervise: a killed worker rank, the job relaunched, the run finishes with exit 0" test $code -eq 0
check "  (the supervisor relaunched it once, with the reason)" \
  grep -q "the command ended with .*: relaunch 1 of 5" "$tmp/killed.err"
check "  (its best fitness and best.json are the uninterrupted run's)" same_run killed
check "  (stats.csv has each generation once)" \
  bash -c "[ \"\$(cut -d, -f1 '$tmp/killed/stats.csv' | tail -n +2 | tr '\n' ' ')\" = '1 2 3 4 5 6 7 8 9 10 11 12 ' ]"

# a stopped worker: its job goes to the other rank after --job-timeout, and the job ends
timeout 240 "${mpi[@]}" "${run[@]}" --job-timeout 2 --out "$tmp/stopped" > "$tmp/stopped.json" \
  2> "$tmp/stopped.err" &
job=$!
wait_checkpoint "$tmp/stopped"
w=$(rank_pid $job 1)
check "a worker rank of the job is found" test -n "$w"
[ -n "$w" ] && { victims+=("$w"); kill -STOP "$w"; }
wait $job
code=$?
check "--job-timeout 2: a stopped worker rank, the run finishes and the job ends with exit 0" test $code -eq 0
check "  (its best fitness and best.json are the uninterrupted run's)" same_run stopped
ended() { [ -n "$1" ] && { ! kill -0 "$1" 2> /dev/null || [ "$(awk '{print $3}' "/proc/$1/stat")" = Z ]; }; }
check "  (the stopped rank was ended with the job)" ended "$w"
exit $fail
