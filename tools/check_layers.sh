#!/usr/bin/env bash
# layer lint: fails when a lower layer includes a higher one (see docs/architecture.md).
#
# layers, lowest first: common robot kinematics sim net results skill sampling reduce task
# optimize eval behavior planning learn server report, then apps/ on top.
#  - a file in src/ksobi/<layer>/ may include "ksobi/<other>/..." only when <other> is at
#    or below <layer>;
#  - net, optimize and results may include only common (and themselves);
#  - sim/mujoco and sim/simspark are backends of sim: they may include sim, kinematics, robot,
#    common (and themselves), sim/simspark also net (the protocol codecs); the sim core includes
#    neither, and neither includes the other;
#  - sim/worlds (the world factory) is the one unit that knows both backends;
#  - above sim, only sim/worlds and server include sim/mujoco (unit tests and the
#    benchmarks, bench/ and apps/*/bench_*, may: they build embedded worlds directly; the
#    other verbs in apps/ may not);
#  - only src/ksobi/sim/mujoco (and apps/, bench/) may include <mujoco/...>;
#  - only src/ksobi/eval/mpi (and apps/) may include <mpi.h>;
#  - nothing under src/ includes anything from apps/.
# a new layer directory must be added to the table below before it passes.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

dirs=()
for d in src tests bench apps; do
  [[ -d $d ]] && dirs+=("$d")
done
[[ ${#dirs[@]} -eq 0 ]] && { echo "check_layers: nothing to scan"; exit 0; }

# one grep over every source file, then one awk pass over its include lines
{ grep -rnE --include='*.h' --include='*.cc' --include='*.hpp' --include='*.cpp' \
    '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]' "${dirs[@]}" || [[ $? -eq 1 ]]; } |
awk '
BEGIN {
  n = split("common robot kinematics sim net results skill sampling reduce task optimize eval behavior planning learn server report", order, " ")
  for (i = 1; i <= n; i++) rank[order[i]] = i
  # units that may include only common (besides themselves)
  only_common["net"] = 1; only_common["optimize"] = 1; only_common["results"] = 1
  # sim backends and what they may include (besides themselves)
  backend["sim/mujoco"] = 1; backend["sim/simspark"] = 1
  # the world factory over both backends
  factory_may["sim"] = 1; factory_may["sim/mujoco"] = 1; factory_may["sim/simspark"] = 1
  factory_may["net"] = 1; factory_may["kinematics"] = 1; factory_may["robot"] = 1
  factory_may["common"] = 1
  backend_may["sim"] = 1; backend_may["kinematics"] = 1; backend_may["robot"] = 1
  backend_may["common"] = 1
  # sim/simspark speaks the SimSpark protocols through net (ranked above sim)
  simspark_may["net"] = 1
  bad = 0; files = 0; lines = 0
}

function report(where, text, why) {
  printf "%s: %s  (%s)\n", where, text, why
  bad++
}

# "sim/mujoco/x.h" -> "sim/mujoco"; "sim/x.h" -> "sim"; "robot/x.h" -> "robot"
function unit_of(rel,    parts, k) {
  k = split(rel, parts, "/")
  if (k < 2) return ""
  if (parts[1] == "sim" && k >= 3 && (parts[2] == "mujoco" || parts[2] == "simspark" || parts[2] == "worlds"))
    return "sim/" parts[2]
  return parts[1]
}

function layer_of(u) { sub(/\/.*/, "", u); return u }

function allowed(from, to, is_test) {
  if (from == to) return 1
  if (from == "sim/worlds") return to in factory_may
  if (to == "sim/worlds") return rank[layer_of(from)] > rank["sim"]
  if (to == "sim/mujoco" && !is_test && layer_of(from) != "sim" && layer_of(from) != "server") return 0
  if (from in only_common) return to == "common"
  if (from in backend) return (to in backend_may) || (from == "sim/simspark" && to in simspark_may)
  if (to in backend) return rank[layer_of(from)] > rank["sim"]
  return rank[layer_of(to)] <= rank[layer_of(from)]
}

{
  # path:line:text (paths here hold no colon)
  p1 = index($0, ":"); path = substr($0, 1, p1 - 1); rest = substr($0, p1 + 1)
  p2 = index(rest, ":"); lineno = substr(rest, 1, p2 - 1); text = substr(rest, p2 + 1)
  sub(/^[[:space:]]+/, "", text); sub(/[[:space:]]+$/, "", text)
  if (!match(text, /[<"][^>"]+[>"]/)) next
  inc = substr(text, RSTART + 1, RLENGTH - 2)
  where = path ":" lineno
  if (!(path in seen)) { seen[path] = 1; files++ }
  lines++

  in_src = path ~ /^src\//
  in_apps_or_bench = path ~ /^(apps|bench)\//

  # mujoco and mpi headers stay in their backends
  if (inc ~ /^mujoco\// && path !~ /^src\/ksobi\/sim\/mujoco\// && !in_apps_or_bench)
    report(where, text, "only src/ksobi/sim/mujoco may include mujoco")
  if ((inc ~ /(^|\/)mpi\.h$/ || inc ~ /^mpi\//) && path !~ /^src\/ksobi\/eval\/mpi\//)
    report(where, text, "only src/ksobi/eval/mpi may include mpi.h")

  # the verbs build their worlds through sim/worlds; only the benchmarks see the backend
  is_bench = path ~ /^bench\// || path ~ /^apps\/[^\/]+\/bench_[^\/]*$/
  if (path ~ /^apps\// && !is_bench && (inc ~ /^mujoco\// || inc ~ /^ksobi\/sim\/mujoco\//))
    report(where, text, "a verb takes its worlds from sim/worlds; only apps/*/bench_* and bench/ see the MuJoCo backend")

  if (!in_src) next

  # nothing in src/ reaches into apps/
  if (inc ~ /(^|\/)apps\//) { report(where, text, "src/ may not include apps/"); next }
  if (inc ~ /(^|\/)\.\.\//) { report(where, text, "include through ksobi/<layer>/..., not ../"); next }

  if (path !~ /^src\/ksobi\//) next
  from = unit_of(substr(path, length("src/ksobi/") + 1))
  if (!(layer_of(from) in rank)) {
    report(where, text, "file is in no known layer: add its layer to tools/check_layers.sh")
    next
  }
  if (inc !~ /^ksobi\//) next
  to = unit_of(substr(inc, length("ksobi/") + 1))
  if (!(layer_of(to) in rank)) {
    report(where, text, "includes no known layer")
    next
  }
  if (!allowed(from, to, path ~ /\/test\//))
    report(where, text, from " may not include " to)
}

END {
  if (bad > 0) {
    printf "check_layers: %d violation(s)\n", bad
    exit 1
  }
  printf "check_layers: ok (%d includes in %d files)\n", lines, files
}
'
