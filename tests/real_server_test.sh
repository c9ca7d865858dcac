#!/usr/bin/env bash
# ksobi against the league's real server, rcssserver3d 0.7.3 (tools/rcss.sh), on loopback:
# every --sim simspark:// verb connects, runs its episodes without a world fault, and reads
# the real server's ground truth. ksobi binary as $1, repo root as $2.
# Exit 77 (ctest: skipped) with the reason only where the server is not installed.
set -u
ksobi=$1
root=$2
tmp=$(mktemp -d)
servers=()
cleanup() {
  for m in "${servers[@]}"; do "$root/tools/rcss.sh" stop "$m"; done
  rm -rf "$tmp"
}
trap cleanup EXIT
if ! "$root/tools/rcss.sh" check; then
  echo "SKIP: rcssserver3d is not installed (tools/rcss.sh install; .ci/run installs it from ../shared/peers)"
  exit 77
fi
fail=0
check() {  # check NAME CONDITION...
  local name=$1
  shift
  if "$@"; then echo "ok   $name"; else echo "FAIL $name"; fail=1; fi
}
start() {  # start [rcss-start options]: sets sim=simspark://127.0.0.1:A,M
  # one server at a time: a sync server left without agents spins at full CPU, and two of
  # them starve the one under test on a 2-core machine
  local r m0
  for m0 in "${servers[@]}"; do "$root/tools/rcss.sh" stop "$m0"; done
  servers=()
  r=$("$root/tools/rcss.sh" start "$@") || { echo "FAIL could not start rcssserver3d"; exit 1; }
  read -r a m pid <<< "$r"
  servers+=("$m")
  sim="simspark://127.0.0.1:$a,$m"
  echo "rcssserver3d $pid at $sim ($*)"
}

start --config sync
# every shipped kick, one trial each: the episode runs to its end on the real server
for s in kick_short_left.json learned_kick.json teacher_kick.xml kickoff_kicker.json stand.json; do
  "$ksobi" evaluate "$root/data/skills/$s" --sim "$sim" --trials 1 --seed 3 --json > "$tmp/$s.out" 2> "$tmp/$s.err"
  code=$?
  check "evaluate $s on rcssserver3d exits 0" test $code -eq 0
  check "evaluate $s on rcssserver3d: no world fault" python3 -c "
import json, sys
r = json.load(open('$tmp/$s.out'))
bad = [t for t in r['per_trial'] if t['failure'] == 'world_fault']
print('   ', '$s', 'failure', r['failure'], 'ball', r['ball_final'], bad[0]['detail'] if bad else '')
sys.exit(1 if bad or r['trials'] != 1 else 0)"
done
# the short kick moves the ball forward there too (the real server's ground truth)
check "the short kick moves the ball on rcssserver3d" python3 -c "
import json, sys
r = json.load(open('$tmp/kick_short_left.json.out'))
sys.exit(0 if r['failure'] is None and r['ball_final'][0] > 0.5 else 1)"
# standing moves nothing: the ball stays where the trial's noise placed it, as embedded (the
# server's monitor does not send a move under 5 mm; the placement stands for it)
"$ksobi" evaluate "$root/data/skills/stand.json" --trials 1 --seed 3 --json > "$tmp/stand_emb.json" 2> /dev/null
check "standing leaves the ball at its placement on rcssserver3d" python3 -c "
import json, sys
r, e = json.load(open('$tmp/stand.json.out')), json.load(open('$tmp/stand_emb.json'))
d = [abs(a - b) for a, b in zip(r['ball_final'], e['ball_final'])]
print('    ball', r['ball_final'], 'embedded', e['ball_final'])
sys.exit(0 if max(d) < 0.001 and abs(e['ball_final'][0]) + abs(e['ball_final'][1]) > 0.0005 else 1)"

# two trials in one connection: Reset() between them keeps the agent (one scene per run)
"$ksobi" evaluate "$root/data/skills/kick_short_left.json" --sim "$sim" --trials 3 --seed 5 --json > "$tmp/three.json" 2>&1
check "three trials on rcssserver3d without a fault" python3 -c "
import json, sys
r = json.load(open('$tmp/three.json'))
sys.exit(0 if r['trials'] == 3 and all(t['failure'] != 'world_fault' for t in r['per_trial']) else 1)"

# a connect budget below the scene creation is a clear world fault, and the server goes on
"$ksobi" evaluate "$root/data/skills/stand.json" --sim "$sim" --trials 1 --connect-timeout 50 --json > "$tmp/short.json" 2>&1
check "a 50 ms connect budget is a world fault naming it" grep -q "of connecting" "$tmp/short.json"
"$ksobi" evaluate "$root/data/skills/kick_short_left.json" --sim "$sim" --trials 1 --seed 3 --json > "$tmp/after.json" 2>&1
check "after an abandoned connection the server still serves" python3 -c "
import json, sys
r = json.load(open('$tmp/after.json'))
sys.exit(0 if r['failure'] is None else 1)"

# an embedded optimization's choice validated on the real server
"$ksobi" optimize "$root/data/skills/kick_short_left.json" --population 4 --generations 1 --threads 2 --validate 2 \
  --validate-sim "$sim" --out "$tmp/vsim" --json > "$tmp/vsim.json" 2> "$tmp/vsim.err"
check "optimize --validate-sim validates on rcssserver3d" python3 -c "
import json, sys
r = json.load(open('$tmp/vsim.json'))
v = json.load(open('$tmp/vsim/validation.json'))
print('    validation on rcssserver3d:', [(o['option'], round(o['fitness'], 2), o['failure_rate']) for o in v['options']])
ok = r['validation_sim'] == ['$sim'] and len(v['options']) >= 1 and all(o['trials'] == 2 for o in v['options'])
sys.exit(0 if ok else 1)"

# an optimization on the real server, resumed on a new one (--sim given again)
"$ksobi" optimize "$root/data/skills/kick_short_left.json" --population 2 --generations 1 --sim "$sim" \
  --out "$tmp/sopt" --json > "$tmp/sopt.json" 2> "$tmp/sopt.err"
first_sim=$sim
start --config sync
"$ksobi" optimize --resume "$tmp/sopt" --generations 2 --sim "$sim" --json > "$tmp/sopt2.json" 2> "$tmp/sopt2.err"
check "optimize runs on rcssserver3d and resumes on another one" python3 -c "
import json, sys
a, b = json.load(open('$tmp/sopt.json')), json.load(open('$tmp/sopt2.json'))
print('    optimization on rcssserver3d:', a['evaluations'], 'then', b['evaluations'], 'evaluations')
sys.exit(0 if a['evaluations'] == 2 and b['evaluations'] == 4 and '$first_sim' != '$sim' else 1)"

# the transfer table: one kick on both worlds, the same trials
"$ksobi" transfer "$root/data/skills/kick_short_left.json" --sim "$sim" --trials 2 --json > "$tmp/transfer.json" 2>&1
check "transfer compares the worlds" python3 -c "
import json, sys
r = json.load(open('$tmp/transfer.json'))['kicks'][0]
e, s = r['embedded'], r['server']
print('    short kick: embedded %.2f m, rcssserver3d %.2f m' % (e['distance'], s['distance']))
sys.exit(0 if s['world_faults'] == 0 and e['distance'] > 1 and s['distance'] > 0.3 and r['distance_ratio'] > 0 else 1)"

# the two-agent kick-off: one connection per player, both in lockstep on the lab
# configuration (a monitor frame every cycle)
start --config lab
"$ksobi" kickoff evaluate --trials 2 --sim "$sim" --json > "$tmp/ko.json" 2> "$tmp/ko.err"
check "kickoff evaluate runs two agents on rcssserver3d" python3 -c "
import json, sys
r = json.load(open('$tmp/ko.json'))
print('    kick-off on rcssserver3d:', r['goals'], 'goals,', r['failure_counts'])
sys.exit(0 if r['trials'] == 2 and 'world_fault' not in r['failure_counts'] and r['sim'] == ['$sim'] else 1)"

# the kick-off optimized on the real server: one worker per server, each with two agents;
# resumed with --sim naming the server again (its ports change between sessions)
"$ksobi" kickoff optimize --population 2 --generations 1 --trials 1 --seed 3 --sim "$sim" \
  -o "$tmp/koopt" --json > "$tmp/koopt.json" 2> "$tmp/koopt.err"
first_sim=$sim
start --config lab
"$ksobi" kickoff optimize --resume "$tmp/koopt" --generations 2 --sim "$sim" --json \
  > "$tmp/koopt2.json" 2> "$tmp/koopt2.err"
check "kickoff optimize runs on rcssserver3d and resumes there" python3 -c "
import json, sys
a, b = json.load(open('$tmp/koopt.json')), json.load(open('$tmp/koopt2.json'))
c = json.load(open('$tmp/koopt/config.json'))['world']
print('    kick-off optimization:', a['evaluations'], 'then', b['evaluations'], 'evaluations, sim', c['sim'])
sys.exit(0 if a['evaluations'] == 2 and b['evaluations'] == 4 and c['sim'] == ['$first_sim'] and '$first_sim' != '$sim' else 1)"

# a per-cycle trace on the lab configuration (a monitor frame every cycle), replayed embedded
start --config kicklab
"$ksobi" trace "$root/data/skills/kick_short_left.json" --sim "$sim" -o "$tmp/short.csv" --json > "$tmp/trace.json" 2>&1
check "trace records a kick on rcssserver3d" python3 -c "
import json, sys
r = json.load(open('$tmp/trace.json'))
print('    trace:', r['cycles'], 'cycles, ball', r['ball_final'], r['failure'], r['detail'])
sys.exit(0 if r['cycles'] > 300 and r['ball_final'][0] > 0.5 else 1)"
"$ksobi" calibrate --trace "$tmp/short.csv" --json > "$tmp/cal.json" 2>&1
check "calibrate --trace compares the real trace with its embedded replay" python3 -c "
import json, sys
r = json.load(open('$tmp/cal.json'))['traces'][0]
print('    joints %.2f deg RMS, torso height %.4f m RMS, contact %.1f %%' % (r['joint_deg']['rms'], r['torso_height']['rms'], 100 * r['foot_contact_agreement']))
# the real server's ground truth moves (the torso was once stuck at its placement)
sys.exit(0 if r['cycles'] > 300 and r['joint_deg']['rms'] < 5 and r['foot_contact_agreement'] > 0.5 else 1)"
python3 - "$tmp/short.csv" <<'PY' || { echo "FAIL the trace's torso ground truth moves"; fail=1; }
import csv, sys
rows = list(csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith('#')))
z = [float(r['torso_z']) for r in rows]
sys.exit(0 if max(z) - min(z) > 0.005 and len(set(z)) > 20 else 1)
PY

# the legs on the real server (data/walk/normal.md, docs/getup.md: 0.58-0.61 m/s forward,
# 1 fall in 30 courses; get-ups from the back and the front 10 of 10 each)
start --config sync
"$ksobi" walk run --set normal --forward 1 --seconds 10 --sim "$sim" --json > "$tmp/walk.json"
check "the normal walk goes on rcssserver3d" python3 -c "
import json, sys
r = json.load(open('$tmp/walk.json'))
print('    %.3f m/s, heading drift %.1f deg, fell %s' % (r['speed_mps'], r['heading_drift_deg'], r['fell']))
sys.exit(0 if not r['fell'] and r['speed_mps'] > 0.45 and abs(r['heading_drift_deg']) < 15 else 1)"
"$ksobi" walk evaluate --set normal --trials 3 --seed 1 --sim "$sim" --json > "$tmp/course.json"
check "go-to-target courses on rcssserver3d" python3 -c "
import json, sys
r = json.load(open('$tmp/course.json'))
print('    targets %d/%d, fall rate %.2f' % (r['targets_reached'], r['targets_total'], r['fall_rate']))
sys.exit(0 if r['faults'] == 0 and r['targets_reached'] >= 20 and r['fall_rate'] <= 1 / 3 else 1)"
for from in back front; do
  "$ksobi" getup evaluate --from $from --trials 3 --seed 5000 --sim "$sim" --json > "$tmp/getup_$from.json"
  check "the get-up from the $from stands on rcssserver3d" python3 -c "
import json, sys
r = json.load(open('$tmp/getup_$from.json'))
print('    %d of %d stood, mean %s s' % (r['successes'], r['trials'], r['mean_time_s']))
sys.exit(0 if r['faults'] == 0 and r['successes'] >= 2 and r['mean_time_s'] < 5 else 1)"
done

# the approach on the real server (README, "The approach": the third-size box 98 % of 100,
# from anywhere ...): a plant and a kick from the box, a walk to a ball and a kick
"$ksobi" approach experiment --box 0.033 --trials 4 --reference-trials 2 --seed 1 --sim "$sim" --json > "$tmp/approach_box.json"
check "the approach kicks from the third-size box on rcssserver3d" python3 -c "
import json, sys
r = json.load(open('$tmp/approach_box.json'))
print('    %d of %d, %.2f m (fixed spot %.2f m), failures %s' % (r['successes'], r['trials'], r['mean_distance_m'] or 0, r['reference_distance_m'], r['failures']))
sys.exit(0 if 'world_fault' not in r['failures'] and r['successes'] >= 3 else 1)"
"$ksobi" approach evaluate --trials 4 --reference-trials 2 --seed 1 --sim "$sim" --json > "$tmp/approach_any.json"
check "the approach walks to a ball and kicks on rcssserver3d" python3 -c "
import json, sys
r = json.load(open('$tmp/approach_any.json'))
print('    %d of %d, time to kick %s s, failures %s' % (r['successes'], r['trials'], r['mean_time_to_kick_s'], r['failures']))
sys.exit(0 if 'world_fault' not in r['failures'] and r['successes'] >= 1 else 1)"

# the charging rule (7.6) as the embedded referee has it: a walker at full speed into a
# standing opponent is taken off to (-0.6 (7 - 4), -10.5); at 0.3 m/s it is not. The real
# server's walk does not always meet the other at full speed (0.53 m/s once, not taken off):
# up to three full-speed trials, one charged is enough
for k in 1 2 3; do
  start --config sync
  "$ksobi" rules charging --sim "$sim" --json > "$tmp/charge_fast_$k.json"
  python3 -c "import json, sys; sys.exit(0 if json.load(open('$tmp/charge_fast_$k.json'))['charged'] else 1)" && break
done
start --config sync
"$ksobi" rules charging --speed 0.3 --gap 1.2 --sim "$sim" --json > "$tmp/charge_slow.json"
check "the charging rule on rcssserver3d: the full-speed walker is taken off, the slow one not" python3 -c "
import json, sys, glob
fast = [json.load(open(f)) for f in sorted(glob.glob('$tmp/charge_fast_*.json'))]
b = json.load(open('$tmp/charge_slow.json'))
for a in fast:
    print('    fast: charged %s %.2f s after contact at %.2f m/s, to %s' % (a['charged'], a['time_s'] - a['contact_s'], a['speed_mps'], a['walker_end']))
print('    slow: charged %s, contact at %.2f m/s' % (b['charged'], b['speed_mps']))
a = fast[-1]
sys.exit(0 if a['charged'] and abs(a['walker_end'][0] + 1.8) < 0.3 and abs(a['walker_end'][1] + 10.5) < 0.3
         and not b['charged'] and b['contact_s'] > 0 and not b['fault'] else 1)"

# league agents (issue 21): a game of 3 a side on a fresh server, each player a `ksobi agent`
# process on the agent port only (its world model from the perceptors), this one the referee
start --config sync
"$ksobi" game --server "$sim" --players 3 --play-time 20 --agents-out "$tmp" --json > "$tmp/sgame.json"
check "a game of league agents on rcssserver3d: no crash, every agent localized" python3 -c "
import json, sys
r = json.load(open('$tmp/sgame.json'))
a = r['agent_results']
print('    %d:%d after %.1f s (%.2f x real time), falls %s, agents %d joined %d crashed %d, localized %s' % (r['score_left'], r['score_right'], r['game_time_s'], r['real_time_factor'], r['falls'], r['agents'], r['agents_joined'], r['agents_crashed'], [round(x.get('localized_fraction', 0), 2) for x in a]))
ok = (not r['fault'] and r['agents'] == 6 and r['agents_joined'] == 6 and r['agents_crashed'] == 0
      and r['game_time_s'] >= 20 - 1e-3
      and all(x['ended'] == 'stopped' and not x['fault'] and x['localized_fraction'] > 0.8 for x in a))
sys.exit(0 if ok else 1)"
# one agent in real-time mode: the server's 50 cycles a second, the agent keeping up
start --config realtime
"$ksobi" agent --port "$a" --unum 2 --max-time 4 --json > "$tmp/rt_agent.json" 2> "$tmp/rt_agent.err"
check "an agent keeps up with rcssserver3d in real time" python3 -c "
import json, sys
r = json.load(open('$tmp/rt_agent.json'))
print('    %d cycles in 4 s, localized %.2f, ended %s' % (r['cycles'], r['localized_fraction'], r['ended']))
sys.exit(0 if not r['fault'] and r['ended'] == 'max_time' and r['cycles'] >= 100 and r['localized_fraction'] > 0.8 else 1)"

exit $fail
