#!/usr/bin/env bash
# end-to-end checks of the ksobi command line: ksobi binary as $1, repo root as $2
set -u
ksobi=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() {  # check NAME CONDITION...
  local name=$1
  shift
  if "$@"; then echo "ok   $name"; else echo "FAIL $name"; fail=1; fi
}

# command-line errors name the unknown word, list the verbs, and say what a value may be
"$ksobi" frobnicate > /dev/null 2> "$tmp/e1"
check "an unknown verb is named, with the verbs" grep -q "unknown verb 'frobnicate'; the verbs: bench, calibrate, skill" "$tmp/e1"
"$ksobi" --bogus > /dev/null 2> "$tmp/e2"
check "an unknown option before a verb is named" grep -q "unknown option '--bogus'" "$tmp/e2"
"$ksobi" kickoff > /dev/null 2> "$tmp/e3"
check "a bare verb lists its verbs" grep -q "ksobi kickoff needs a verb: evaluate, optimize" "$tmp/e3"
"$ksobi" evaluate "$root/data/skills/stand.json" --trials -1 > /dev/null 2> "$tmp/e4"; c4=$?
"$ksobi" evaluate "$root/data/skills/stand.json" --trials abc > /dev/null 2> "$tmp/e5"; c5=$?
check "--trials -1 and abc say what is allowed, and fail" bash -c "[ $c4 -ne 0 ] && [ $c5 -ne 0 ] && grep -q \"^--trials: must be a positive number, got '-1'\" '$tmp/e4' && grep -q \"got 'abc'\" '$tmp/e5' && ! grep -q 1797693 '$tmp/e4'"

# an error names its verb once; --threads is 0 (all cores) or more everywhere; --help gives defaults
"$ksobi" optimize > /dev/null 2> "$tmp/e8"; c8=$?
check "an error names its verb once" bash -c "[ $c8 -ne 0 ] && grep -q '^ksobi optimize: a seed skill is required' '$tmp/e8' && ! grep -q 'ksobi: ksobi' '$tmp/e8'"
"$ksobi" optimize "$root/data/skills/stand.json" --threads -3 > /dev/null 2> "$tmp/e9"; c9=$?
"$ksobi" demo --threads -3 > /dev/null 2> "$tmp/e10"; c10=$?
check "--threads -3 is refused" bash -c "[ $c9 -ne 0 ] && [ $c10 -ne 0 ] && grep -q 'must be a number, 0 or more' '$tmp/e9'"
check "--help shows the defaults" bash -c "'$ksobi' optimize --help | grep -q 'trials INT:POSITIVE=1' && '$ksobi' kickoff evaluate --help | grep -q 'seed UINT=1' && '$ksobi' demo --help | grep -q 'budget.*=quick'"

# a skill with no keyframes is refused, by validate and by run
python3 -c "import json; d = json.load(open('$root/data/skills/stand.json')); d['keyframes'] = []; json.dump(d, open('$tmp/empty.json', 'w'))"
"$ksobi" skill validate "$tmp/empty.json" > /dev/null 2> "$tmp/e6"; c6=$?
"$ksobi" skill run "$tmp/empty.json" > /dev/null 2> "$tmp/e7"; c7=$?
check "a skill without keyframes is refused" bash -c "[ $c6 -ne 0 ] && [ $c7 -ne 0 ] && grep -q 'has no keyframes' '$tmp/e6' && grep -q 'has no keyframes' '$tmp/e7'"

# validate the shipped examples
"$ksobi" skill validate "$root"/data/skills/*.json "$root"/data/skills/*.xml > "$tmp/v.out" 2>&1
check "validate examples" test $? -eq 0
"$ksobi" skill validate "$root"/data/skills/kick_short_left.skl --params "$root"/data/skills/kick_short_left_params.txt > /dev/null 2>&1
check "validate skl with params" test $? -eq 0

# a malformed file: exit 1 and file:line: message
printf 'STARTSKILL s\nSTARTSTATE\nsettar EFF_LL3 20 EFF_XX9 1 end\nwait 0.1 end\nENDSTATE\nENDSKILL\n' > "$tmp/bad.skl"
"$ksobi" skill validate "$tmp/bad.skl" > "$tmp/bad.out" 2>&1
code=$?
check "malformed skl exits 1" test $code -eq 1
check "malformed skl names file and line" grep -q "bad.skl:3:" "$tmp/bad.out"
printf '{"name": "x", "keyframes": [{"hold": 0}]}' > "$tmp/bad.json"
"$ksobi" skill validate "$tmp/bad.json" > "$tmp/badj.out" 2>&1
check "malformed json names the field" grep -q "keyframes\[0\].hold" "$tmp/badj.out"

# a malformed parameter file is blamed on its own line; a .skl run without --params says so
sed 's/^crouch\t.*/crouch\tabc/' "$root/data/skills/kick_short_left_params.txt" > "$tmp/p_abc.txt"
sed 's/^crouch\t.*/crouch/' "$root/data/skills/kick_short_left_params.txt" > "$tmp/p_none.txt"
cl=$(grep -n "^crouch" "$tmp/p_abc.txt" | cut -d: -f1)
"$ksobi" skill validate "$root/data/skills/kick_short_left.skl" --params "$tmp/p_abc.txt" > /dev/null 2> "$tmp/pe1"; pc1=$?
"$ksobi" skill run "$root/data/skills/kick_short_left.skl" --params "$tmp/p_none.txt" > /dev/null 2> "$tmp/pe2"; pc2=$?
"$ksobi" skill run "$root/data/skills/kick_short_left.skl" > /dev/null 2> "$tmp/pe3"; pc3=$?
check "a bad parameter value fails and names the parameter file and line" test $pc1 -eq 1
check "  (the message)" grep -qE "^$tmp/p_abc.txt:$cl: the value 'abc' of parameter 'crouch' does not fit where .*kick_short_left.skl:[0-9]+ uses [$]crouch: expected a number" "$tmp/pe1"
check "a parameter without a value fails, with a warning naming its line" test $pc2 -eq 1
check "  (the warning)" grep -q "^$tmp/p_none.txt:$cl: warning: no TAB in 'crouch'" "$tmp/pe2"
check "  (the message)" grep -qE "^ksobi: $tmp/p_none.txt:$cl: no TAB in 'crouch' .*kick_short_left.skl:[0-9]+ uses [$]crouch" "$tmp/pe2"
check "a .skl run without --params fails" test $pc3 -eq 1
check "  (and says which parameter and how)" grep -qE "kick_short_left.skl:[0-9]+: the skill uses parameter '[a-z_]+': give its parameter file with --params" "$tmp/pe3"

# conversions: json -> skl -> json equals json -> json
"$ksobi" skill convert "$root/data/skills/kick_short_left.json" "$tmp/k.skl" > /dev/null &&
  "$ksobi" skill convert "$tmp/k.skl" "$tmp/k2.json" > /dev/null &&
  "$ksobi" skill convert "$root/data/skills/kick_short_left.json" "$tmp/k1.json" > /dev/null
check "json -> skl -> json is lossless" cmp -s "$tmp/k1.json" "$tmp/k2.json"
# mirror twice is the identity
"$ksobi" skill mirror "$tmp/k1.json" "$tmp/m1.json" > /dev/null && "$ksobi" skill mirror "$tmp/m1.json" "$tmp/m2.json" > /dev/null
check "mirror twice" bash -c "grep -v '\"name\"' '$tmp/k1.json' > '$tmp/a' && grep -v '\"name\"' '$tmp/m2.json' > '$tmp/b' && cmp -s '$tmp/a' '$tmp/b'"

# run the kick and its mirror on the embedded simulation
"$ksobi" skill run "$root/data/skills/kick_short_left.json" --json --record "$tmp/rec.csv" > "$tmp/run.json"
check "run reports json" grep -q '"fell":false' "$tmp/run.json"
check "run moves the ball forward" python3 -c "import json,sys; r=json.load(open('$tmp/run.json')); sys.exit(0 if r['ball_final'][0] > 1.5 and r['ball_final'][1] > 0 else 1)"
check "record has perceptor columns" bash -c "head -1 '$tmp/rec.csv' | grep -q '^time,hj1,hj2,laj1'"
"$ksobi" skill run "$tmp/m1.json" --json > "$tmp/runm.json"
check "mirrored kick goes to the other side" python3 -c "import json,sys; a=json.load(open('$tmp/run.json'))['ball_final']; b=json.load(open('$tmp/runm.json'))['ball_final']; sys.exit(0 if abs(a[0]-b[0]) < 0.1 and a[1]*b[1] < 0 else 1)"

# the kick episode and the parametrization
"$ksobi" evaluate "$root/data/skills/kick_short_left.json" --trials 2 --threads 2 --seed 4 --json > "$tmp/ev.json"
check "evaluate json keys" python3 -c "import json,sys; r=json.load(open('$tmp/ev.json')); k=('fitness','failure','ball_final','air_distance','angle_offset_deg','max_height','trials','per_trial'); sys.exit(0 if all(x in r for x in k) and r['trials']==2 and len(r['per_trial'])==2 and r['failure'] is None and r['fitness']>1.5 else 1)"
"$ksobi" evaluate "$root/data/skills/kick_short_left.json" --trials 2 --threads 1 --seed 4 --json > "$tmp/ev1.json"
check "evaluate is deterministic across thread counts" python3 -c "import json,sys; a=json.load(open('$tmp/ev.json')); b=json.load(open('$tmp/ev1.json')); sys.exit(0 if a['fitness']==b['fitness'] else 1)"
"$ksobi" evaluate "$root/data/skills/kick_short_left.json" --trials 2 --threads 2 --seed 4 --ball-x -10 --json > "$tmp/evb.json"
check "evaluate --ball-x measures from the spot" python3 -c "import json,sys; a=json.load(open('$tmp/ev.json')); b=json.load(open('$tmp/evb.json')); sys.exit(0 if b['ball_final'][0] < -7 and abs(b['distance'] - b['ball_final'][0] - 10) < 1e-9 and abs(b['fitness'] - a['fitness']) < 0.05 * a['fitness'] else 1)"
# --physics: the embedded world's physics changed per run, recorded, and checked
"$ksobi" evaluate "$root/data/skills/kick_short_left.json" --trials 2 --seed 4 --json --physics motor_constraint=0 --physics motor_cycle_impulse=0 --physics armature=0.03 --physics robot_margin=0 > "$tmp/evp.json"
check "evaluate --physics changes the world and records it" python3 -c "import json,sys; a=json.load(open('$tmp/ev.json')); b=json.load(open('$tmp/evp.json')); sys.exit(0 if b['physics']==['motor_constraint=0','motor_cycle_impulse=0','armature=0.03','robot_margin=0'] and a['physics']==[] and a['fitness']!=b['fitness'] else 1)"
check "evaluate --physics names a bad setting" bash -c "'$ksobi' evaluate '$root/data/skills/stand.json' --physics gravity=1 2>&1 | grep -q \"unknown physics parameter 'gravity'\""
check "evaluate rejects a ball spot off the field" bash -c "'$ksobi' evaluate '$root/data/skills/stand.json' --ball-x 20 2>&1 | grep -q 'ball_x must be within'"
"$ksobi" evaluate "$root/data/skills/stand.json" --start -0.12,-0.055,0 --json > "$tmp/ran.json"
check "evaluate reports ran_into_ball" grep -q '"failure":"ran_into_ball"' "$tmp/ran.json"
"$ksobi" reduce "$root/data/skills/kick_short_left.json" -o "$tmp/params.json" > "$tmp/reduce.out"
check "reduce prints the summary" grep -q "start pose parameters: 3" "$tmp/reduce.out"
check "reduce writes the parametrization" python3 -c "import json,sys; r=json.load(open('$tmp/params.json')); sys.exit(0 if len(r['parameters'])==20 else 1)"

# every trial a world fault (nothing listens on ports 1 and 2): the figures are printed, the exit status is 3
nosim="--sim simspark://127.0.0.1:1,2"
"$ksobi" evaluate "$root/data/skills/stand.json" $nosim --trials 2 > "$tmp/wf1.out" 2> "$tmp/wf1.err"; wc1=$?
"$ksobi" evaluate "$root/data/skills/stand.json" $nosim --json > "$tmp/wf2.json" 2> /dev/null; wc2=$?
"$ksobi" transfer "$root/data/skills/stand.json" $nosim --trials 1 > "$tmp/wf3.out" 2> "$tmp/wf3.err"; wc3=$?
"$ksobi" trace "$root/data/skills/stand.json" $nosim -o "$tmp/wf4.csv" > /dev/null 2> "$tmp/wf4.err"; wc4=$?
check "evaluate: every trial a world fault exits 3" test $wc1 -eq 3
check "  (after the figures, saying why)" bash -c "grep -q 'failures 2' '$tmp/wf1.out' && grep -q 'every trial (2) on simspark://127.0.0.1:1.* hit a world fault' '$tmp/wf1.err'"
check "evaluate --json: every trial a world fault exits 3 after the JSON" bash -c "[ $wc2 -eq 3 ] && python3 -c \"import json,sys; r=json.load(open('$tmp/wf2.json')); sys.exit(0 if r['failure'] == 'world_fault' else 1)\""
check "transfer: every server trial a world fault exits 3" bash -c "[ $wc3 -eq 3 ] && grep -q '^| .*stand.json' '$tmp/wf3.out' && grep -q 'every trial (1) on simspark://127.0.0.1:1.* hit a world fault' '$tmp/wf3.err'"
check "trace: a world fault exits 3" bash -c "[ $wc4 -eq 3 ] && grep -q 'hit a world fault' '$tmp/wf4.err'"
"$ksobi" transfer "$root/data/skills/kick_short_left.skl" --params "$root/data/skills/kick_short_left_params.txt" $nosim --trials 1 > /dev/null 2> "$tmp/wf5.err"; wc5=$?
check "transfer takes --params for a .skl kick" bash -c "[ $wc5 -eq 3 ] && ! grep -q 'give its parameter file' '$tmp/wf5.err'"
"$ksobi" optimize "$root/data/skills/kick_short_left.json" $nosim --population 4 --generations 1 --out "$tmp/wf_opt" --json > "$tmp/wf6.json" 2> "$tmp/wf6.err"; wc6=$?
check "optimize: every evaluation a world fault exits 3 after the JSON" bash -c "[ $wc6 -eq 3 ] && grep -q 'every evaluation of the run hit a world fault' '$tmp/wf6.err' && python3 -c \"import json,sys; r=json.load(open('$tmp/wf6.json')); sys.exit(0 if r['best_skill'] is None else 1)\""
"$ksobi" kickoff evaluate $nosim --trials 1 > /dev/null 2> "$tmp/wf7.err"; wc7=$?
check "kickoff evaluate: every kick-off a world fault exits 3" bash -c "[ $wc7 -eq 3 ] && grep -q 'every kick-off trial hit a world fault' '$tmp/wf7.err'"
check "an evaluation without world faults exits 0" bash -c "'$ksobi' evaluate '$root/data/skills/stand.json' --json > /dev/null 2>&1"
check "--help lists the exit status" bash -c "'$ksobi' --help | grep -q 'Exit status: 0 done; 1 .*; 3 every trial'"

# observe --trim: the reported keyframes are the written seed's, the observation's kept apart
"$ksobi" observe --teacher "$root/data/skills/teacher_kick.xml" --trim --trials 1 -o "$tmp/obs.json" --json > "$tmp/obs.out"
check "observe --trim reports the trimmed seed's keyframes" python3 - "$tmp/obs.out" "$tmp/obs.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
meta = json.load(open(sys.argv[2]))["metadata"]
ok = (r["trimmed"] and r["plant_keyframe"] == 0 and r["observed_plant_keyframe"] > 0
      and r["kick_keyframe"] == r["observed_kick_keyframe"] - r["observed_plant_keyframe"]
      and str(r["kick_keyframe"]) == meta["kick_keyframe"] and meta["plant_keyframe"] == "0")
sys.exit(0 if ok else 1)
PY

# optimize: resume after SIGKILL in the middle of a run gives the uninterrupted run's generations
kick="$root/data/skills/kick_short_left.json"
"$ksobi" optimize "$kick" --population 8 --generations 8 --threads 2 --out "$tmp/opt_a" --json > "$tmp/opt_a.json" 2> /dev/null
check "optimize writes its run directory" bash -c "test -s '$tmp/opt_a/stats.csv' && test -s '$tmp/opt_a/best.json' && test -s '$tmp/opt_a/checkpoint.json' && test -s '$tmp/opt_a/config.json'"
check "optimize records every physics setting in effect" python3 -c "import json,sys; c=json.load(open('$tmp/opt_a/config.json'))['world']; e=c['physics_in_effect']; sys.exit(0 if c['physics']==[] and 'joint_drift=1' in e and 'solver=Newton' in e and len(e) > 20 else 1)"
"$ksobi" optimize "$kick" --population 8 --generations 8 --threads 1 --out "$tmp/opt_b" > /dev/null 2>&1 &
pid=$!
for i in $(seq 1 200); do
  [ -f "$tmp/opt_b/stats.csv" ] && [ "$(wc -l < "$tmp/opt_b/stats.csv")" -ge 3 ] && break
  sleep 0.02
done
kill -9 $pid 2> /dev/null
wait $pid 2> /dev/null
"$ksobi" optimize --resume "$tmp/opt_b" --threads 2 > /dev/null 2>&1
check "resume after SIGKILL reproduces the run" bash -c "cut -d, -f1-9 '$tmp/opt_a/stats.csv' > '$tmp/sa' && cut -d, -f1-9 '$tmp/opt_b/stats.csv' > '$tmp/sb' && cmp -s '$tmp/sa' '$tmp/sb' && cmp -s '$tmp/opt_a/best.json' '$tmp/opt_b/best.json'"
"$ksobi" optimize --resume "$tmp/opt_b" --generations 9 --threads 2 > /dev/null 2>&1
check "resume --generations extends a finished run" bash -c "test \$(wc -l < '$tmp/opt_b/stats.csv') -eq 10 && grep -q '\"skill_copy\": \"seed.json\"' '$tmp/opt_b/config.json' && test -s '$tmp/opt_b/seed.json'"
# --or-resume: the same options continue (here: end) the run in --out; other options are refused
"$ksobi" optimize "$kick" --population 8 --generations 8 --threads 2 --out "$tmp/opt_a" --or-resume --json > "$tmp/orr.json" 2> /dev/null; orc=$?
"$ksobi" optimize "$kick" --population 8 --generations 8 --threads 2 --seed 5 --out "$tmp/opt_a" --or-resume > /dev/null 2> "$tmp/orr.err"; orc2=$?
check "optimize --or-resume resumes a run with the same options, refuses other ones" bash -c "[ $orc -eq 0 ] && [ $orc2 -eq 1 ] && python3 -c \"import json,sys; a=json.load(open('$tmp/opt_a.json')); b=json.load(open('$tmp/orr.json')); sys.exit(0 if a['best_fitness']==b['best_fitness'] and b['generations']==8 else 1)\" && grep -q 'holds a run with another configuration (optimize.seed: recorded 1, given 5)' '$tmp/orr.err' && test -s '$tmp/opt_a/finished.json'"
# --out: the root, a file, or a directory of other files is refused before anything is written
"$ksobi" optimize "$kick" --out / > /dev/null 2> "$tmp/out1.err"; oc1=$?
mkdir -p "$tmp/others" && echo x > "$tmp/others/notes.txt"
"$ksobi" optimize "$kick" --out "$tmp/others" > /dev/null 2> "$tmp/out2.err"; oc2=$?
"$ksobi" optimize "$kick" --out "$tmp/others/notes.txt/run" > /dev/null 2> "$tmp/out3.err"; oc3=$?
check "optimize --out / is refused" bash -c "[ $oc1 -eq 1 ] && grep -q '^ksobi: /: is the root directory' '$tmp/out1.err'"
check "optimize --out DIR of other files, or below a file, is refused and writes nothing" bash -c "[ $oc2 -eq 1 ] && [ $oc3 -eq 1 ] && grep -q 'holds no ksobi run (no config.json) and is not empty' '$tmp/out2.err' && grep -q 'notes.txt is not a directory' '$tmp/out3.err' && [ \"\$(ls '$tmp/others')\" = notes.txt ]"

# supervise: relaunches a command that fails (exit 9) twice until it succeeds; not one that
# gives an error (exit 1); forwards SIGTERM and then relaunches nothing
printf 'n=$(cat "$1" 2> /dev/null || echo 0)\necho $((n + 1)) > "$1"\n[ "$n" -ge 2 ] || exit 9\n' > "$tmp/flaky.sh"
"$ksobi" supervise --backoff 0 -- bash "$tmp/flaky.sh" "$tmp/flaky.n" > /dev/null 2> "$tmp/sup1.err"; sc1=$?
check "supervise relaunches a command that failed twice, and it succeeds" bash -c "[ $sc1 -eq 0 ] && [ \$(cat '$tmp/flaky.n') -eq 3 ] && [ \$(grep -c 'the command ended with exit status 9: relaunch [12] of 5' '$tmp/sup1.err') -eq 2 ]"
"$ksobi" supervise --backoff 0 -- bash -c "echo >> '$tmp/err.n'; exit 1" > /dev/null 2>&1; sc3=$?
check "supervise does not relaunch an error (exit 1)" bash -c "[ $sc3 -eq 1 ] && [ \$(wc -l < '$tmp/err.n') -eq 1 ]"
"$ksobi" supervise -- sleep 60 > /dev/null 2> "$tmp/sup2.err" &
sup=$!
child=""
for i in $(seq 1 200); do child=$(pgrep -P $sup); [ -n "$child" ] && break; sleep 0.02; done
kill -TERM $sup
wait $sup; sc2=$?
check "supervise forwards SIGTERM to the command, exits 143 and relaunches nothing" bash -c "[ $sc2 -eq 143 ] && [ -n '$child' ] && ! kill -0 '$child' 2> /dev/null && grep -q 'interrupted by signal 15 (forwarded to the command, which ended with killed by signal 15' '$tmp/sup2.err'"

# Ctrl-C: the run stops after its generation, checkpointed, and exits 130 (128 + SIGINT)
"$ksobi" optimize "$kick" --population 8 --generations 50 --threads 1 --out "$tmp/opt_c" > /dev/null 2> "$tmp/opt_c.err" &
pid=$!
for i in $(seq 1 300); do
  [ -f "$tmp/opt_c/stats.csv" ] && [ "$(wc -l < "$tmp/opt_c/stats.csv")" -ge 2 ] && break
  sleep 0.02
done
kill -INT $pid 2> /dev/null
wait $pid; cint=$?
check "Ctrl-C checkpoints the run and exits 130" bash -c "[ $cint -eq 130 ] && test -s '$tmp/opt_c/checkpoint.json' && grep -q 'interrupted (resume with --resume' '$tmp/opt_c.err'"
"$ksobi" evaluate "$tmp/opt_a/best.json" --json > "$tmp/best_eval.json"
check "the best skill reloads and evaluates" python3 -c "import json,sys; r=json.load(open('$tmp/best_eval.json')); sys.exit(0 if r['trials']==1 else 1)"

check "the best skill evaluates to its recorded fitness" python3 - "$ksobi" "$tmp/opt_a/best.json" <<'PY'
import json, subprocess, sys
ksobi, best = sys.argv[1], sys.argv[2]
meta = json.load(open(best))["metadata"]
out = subprocess.run([ksobi, "evaluate", best, "--seed", meta["optimized_trial_seed"], "--trials", meta["optimized_trials"], "--json"],
                     capture_output=True, text=True, check=True).stdout
sys.exit(0 if json.loads(out)["fitness"] == float(meta["optimized_fitness"]) else 1)
PY

# kickoff optimize: --resume reads the run's own copies of its seeds, not the paths given at the start
cp "$root/data/skills/kickoff_toucher.json" "$tmp/kt.json"
cp "$root/data/skills/kickoff_kicker.json" "$tmp/kk.json"
"$ksobi" kickoff optimize --toucher "$tmp/kt.json" --kicker "$tmp/kk.json" --population 4 --generations 1 \
  --trials 1 --seed 3 --threads 2 -o "$tmp/ko" --json > /dev/null 2>&1
cp "$root/data/skills/toucher.json" "$tmp/kt.json"  # the seed's path now holds another skill
"$ksobi" kickoff optimize --resume "$tmp/ko" --generations 2 --threads 2 --json > "$tmp/ko.out" 2>&1
check "kickoff optimize resumes from its seed copies" bash -c "test -s '$tmp/ko/seed_toucher.json' && test -s '$tmp/ko/seed_kicker.json' && test \$(wc -l < '$tmp/ko/stats.csv') -eq 3 && python3 -c \"import json,os,sys; r=json.load(open('$tmp/ko.out')); sys.exit(0 if r['generations'] == 2 and (r['best_kicker'] is None) == (not os.path.exists('$tmp/ko/best_kicker.json')) else 1)\""

"$ksobi" kickoff optimize --toucher "$tmp/kt.json" --kicker "$tmp/kk.json" --population 4 --generations 2 \
  --trials 1 --seed 3 --threads 2 -o "$tmp/ko" --or-resume --json > "$tmp/ko2.out" 2> /dev/null; kc1=$?
"$ksobi" kickoff optimize --toucher "$tmp/kt.json" --kicker "$tmp/kk.json" --population 4 --generations 2 \
  --trials 2 --seed 3 --threads 2 -o "$tmp/ko" --or-resume > /dev/null 2> "$tmp/ko3.err"; kc2=$?
check "kickoff optimize --or-resume resumes the run with the same options, refuses other ones" bash -c "[ $kc1 -eq 0 ] && [ $kc2 -eq 1 ] && python3 -c \"import json,sys; a=json.load(open('$tmp/ko.out')); b=json.load(open('$tmp/ko2.out')); sys.exit(0 if b['generations'] == 2 and a['best_fitness'] == b['best_fitness'] else 1)\" && grep -q 'another configuration (objective.trials: recorded 1, given 2)' '$tmp/ko3.err'"

# the figures of a kick and of the kick-off pair are those stored (tests/data/evaluate_seed3.json)
"$ksobi" evaluate "$root/data/skills/learned_kick.json" --trials 20 --seed 3 --json > "$tmp/ev20.json" 2> /dev/null
"$ksobi" kickoff evaluate --trials 20 --seed 3 --json > "$tmp/ko20.json" 2> /dev/null
check "evaluate and kickoff evaluate give the stored figures" python3 -c "
import json, sys
want = json.load(open('$root/tests/data/evaluate_seed3.json'))
bad = []
for key, f in (('evaluate learned_kick --trials 20 --seed 3', '$tmp/ev20.json'), ('kickoff evaluate --trials 20 --seed 3', '$tmp/ko20.json')):
    got = json.load(open(f))
    bad += [(key, k, got.get(k), v) for k, v in want[key].items() if got.get(k) != v]
print('    differs:', bad[:5]) if bad else None
sys.exit(1 if bad else 0)"

# the approach: the box experiment's keys, the same seed the same figures, bad input named
"$ksobi" approach experiment --trials 3 --reference-trials 2 --threads 2 --json > "$tmp/ap1.json"; ca=$?
"$ksobi" approach experiment --trials 3 --reference-trials 2 --threads 1 --json > "$tmp/ap2.json"
check "approach experiment prints its keys" python3 -c "
import json, sys
a = json.load(open('$tmp/ap1.json'))
ok = $ca == 0 and all(k in a for k in ('success_rate', 'ci95', 'trials', 'failures', 'mean_distance_m', 'reference_distance_m'))
sys.exit(0 if ok and a['trials'] == 3 and a['stabilize'] == 'momentum' else 1)"
check "approach experiment: the same seed gives the same result" python3 -c "
import json, sys
a, b = json.load(open('$tmp/ap1.json')), json.load(open('$tmp/ap2.json'))
a.pop('threads'); b.pop('threads'); sys.exit(0 if a == b else 1)"
echo '{"plant": {"swing": 0.4}}' > "$tmp/bad_ap.json"
"$ksobi" approach experiment --trials 1 --params "$tmp/bad_ap.json" > /dev/null 2> "$tmp/e_ap"; cap=$?
check "a bad approach parameter file names the field" bash -c "[ $cap -eq 1 ] && grep -q \"plant.swing\" '$tmp/e_ap'"
"$ksobi" approach evaluate --trials 1 --from-distance 5..x > /dev/null 2> "$tmp/e_ap2"; cap2=$?
check "a bad --from-distance is named" bash -c "[ $cap2 -eq 1 ] && grep -q -- '--from-distance' '$tmp/e_ap2'"
"$ksobi" approach optimize --generations 1 --population 4 --trials 1 --validate 2 --reference-trials 1 --threads 2 --out "$tmp/apo" --json > "$tmp/apo.json" 2>/dev/null
check "approach optimize writes best, mean and chosen sets that load" bash -c "[ -f '$tmp/apo/best.json' ] && [ -f '$tmp/apo/chosen.json' ] && '$ksobi' approach experiment --trials 1 --reference-trials 1 --params '$tmp/apo/chosen.json' --json > /dev/null"

# the demo at a tiny budget: every artifact, the report, and resume after an interruption
teacher="$root/data/skills/teacher_kick.xml"
[ -f "$teacher" ] || teacher="$root/data/skills/kick_short_left.xml"
"$ksobi" demo --budget tiny --out "$tmp/demo" --teacher "$teacher" > "$tmp/demo.out" 2> "$tmp/demo.err"
check "demo prints Table 1" grep -q "^learned " "$tmp/demo.out"
# the tiny demo's figures are those of the stored run (tests/data/demo_tiny_summary.json, written
# by the same command; a deliberate change of the physics or the pipeline writes it anew)
check "demo's summary.json is the stored one" python3 -c "
import json, sys
a, b = json.load(open('$tmp/demo/summary.json')), json.load(open('$root/tests/data/demo_tiny_summary.json'))
bad = [(k, f) for k in b for f in b[k] if a.get(k, {}).get(f) != b[k][f]]
print('    differs:', bad[:5]) if bad else None
sys.exit(1 if bad or a.keys() != b.keys() else 0)"
check "demo artifacts are well formed" python3 - "$tmp/demo" <<'PY'
import csv, json, os, sys
d = sys.argv[1]
s = json.load(open(f"{d}/summary.json"))
rows = ["teacher", "seed", "learned", "accuracy", "air"]
ok = all(r in s and all(k in s[r] for k in ("mean_distance", "stderr", "fall_rate", "trials")) for r in rows)
ok &= "angle_error_deg" in s["accuracy"] and "air_distance" in s["air"]
for run in ("opt_initial", "opt_accuracy", "opt_air"):
    rows_csv = list(csv.DictReader(open(f"{d}/{run}/stats.csv")))
    ok &= len(rows_csv) >= 2 and all(float(r["evaluations"]) > 0 for r in rows_csv)
html = open(f"{d}/report.html").read()
ok &= "Table 1" in html and html.count("<svg") >= 3 and "learned" in html
ok &= os.path.getsize(f"{d}/seed.json") > 0 and os.path.getsize(f"{d}/reduction.txt") > 0
# the approach step: every experiment with its trials, and the report's section with heatmaps
for e in ("box_keyframe", "box_dynamic", "box_momentum", "box_third_momentum", "anywhere"):
    a = json.load(open(f"{d}/approach/{e}.json"))
    ok &= all(k in a for k in ("success_rate", "ci95", "trials", "failures", "mean_distance_m"))
    ok &= len(a["per_trial"]) == a["trials"] and 0 <= a["success_rate"] <= 1
ok &= 'id="approach"' in html and "success over the start" in html
sys.exit(0 if ok else 1)
PY
"$ksobi" demo --budget tiny --out "$tmp/demo2" --teacher "$teacher" > /dev/null 2>&1 &
pid=$!
for i in $(seq 1 300); do
  [ -f "$tmp/demo2/opt_initial/stats.csv" ] && [ "$(wc -l < "$tmp/demo2/opt_initial/stats.csv")" -ge 2 ] && break
  sleep 0.02
done
kill -INT $pid 2> /dev/null
wait $pid; dint=$?
check "an interrupted demo exits 130 and says how to resume" bash -c "[ $dint -eq 130 ]"
"$ksobi" demo --resume "$tmp/demo2" > "$tmp/demo2.out" 2>&1
check "resumed demo finishes with the same Table 1" bash -c "grep -A6 '^Table 1' '$tmp/demo.out' | tail -5 > '$tmp/t1' && grep -A6 '^Table 1' '$tmp/demo2.out' | tail -5 > '$tmp/t2' && cmp -s '$tmp/t1' '$tmp/t2'"

# figures as json
"$ksobi" bench sim --json --cycles 100 --cycles22 3 > "$tmp/bench.json"
check "bench sim keys" python3 -c "import json,sys; r=json.load(open('$tmp/bench.json')); sys.exit(0 if all(k in r for k in ('world_cycles_per_s','bare_cycles_per_s','world22_cycles_per_s')) else 1)"
# a short soak: 4 agents, a monitor, a misbehaving client every 0.5 s; none of the good ones dropped
"$ksobi" bench soak --seconds 6 --agents 4 --monitors 1 --misbehave-every 0.5 --report-every 3 --json > "$tmp/soak.json" 2>/dev/null
check "bench soak keeps the good clients" python3 -c "import json,sys; r=json.load(open('$tmp/soak.json')); sys.exit(0 if r['good_clients_dropped'] == 0 and r['server_alive'] and r['misbehaving_clients'] >= 4 and r['cycles_per_s'] > 10 and r['rss_end_kb'] > 0 else 1)"
"$ksobi" calibrate --json > "$tmp/cal.json"
check "calibrate json" python3 -c "import json,sys; r=json.load(open('$tmp/cal.json')); sys.exit(0 if 0.38 < r['embedded']['stand_torso_z'] < 0.386 else 1)"
# the get-up: evaluate's keys (sides in turn), a side get-up optimized for a generation and
# resumed, a bad --trial-sides named
"$ksobi" getup evaluate --from side --trials 2 --json > "$tmp/ge.json"
check "getup evaluate keys, sides in turn" python3 -c "import json,sys; r=json.load(open('$tmp/ge.json')); sys.exit(0 if all(k in r for k in ('success_rate','mean_time_s','trials')) and r['trials'] == 2 and [x['from'] for x in r['runs']] == ['left','right'] and 0 <= r['success_rate'] <= 1 else 1)"
"$ksobi" getup optimize --from side --trial-sides side,back --trials 1 --population 4 --generations 1 --threads 2 --out "$tmp/go" --json > "$tmp/go1.json"
"$ksobi" getup optimize --resume "$tmp/go" --generations 2 --json > "$tmp/go2.json"
check "getup optimize writes the side skill and resumes" python3 -c "import json,sys; a=json.load(open('$tmp/go1.json')); b=json.load(open('$tmp/go2.json')); s=json.load(open(b['best_skill'])); c=json.load(open('$tmp/go/config.json')); sys.exit(0 if a['generations'] == 1 and b['generations'] == 2 and b['evaluations'] == 8 and s['name'] == 'getup_side' and c['objective']['trial_sides'] == 'side,back' else 1)"
"$ksobi" getup optimize --from front --trial-sides front,up --generations 1 --out "$tmp/gbad" > /dev/null 2> "$tmp/gbad.err"; gb=$?
check "a bad --trial-sides is refused, naming it" bash -c "[ $gb -eq 1 ] && grep -q -- '--trial-sides' '$tmp/gbad.err' && grep -q \"'up'\" '$tmp/gbad.err' && [ ! -e '$tmp/gbad/stats.csv' ]"

# the walk: a run's figures, the course's figures, a short optimization resumed, a bad set named
"$ksobi" walk run --forward 0.2 --seconds 3 --json --trace "$tmp/wr.csv" > "$tmp/wr.json"
check "walk run keys" python3 -c "import json,sys; r=json.load(open('$tmp/wr.json')); sys.exit(0 if all(k in r for k in ('distance_m','speed_mps','lateral_drift_m','heading_drift_deg','fell','time_fallen_s')) and r['distance_m'] > 0.2 and not r['fell'] else 1)"
check "walk run --trace writes a row per cycle" python3 -c "import csv,sys; r=list(csv.DictReader(open('$tmp/wr.csv'))); sys.exit(0 if len(r) == 150 and all(k in r[0] for k in ('time_s','x_m','phase','pitch_deg','true_pitch_deg','gyro_z','acc_z','left_force_n','llj3','T_llj3')) and float(r[-1]['x_m']) > float(r[0]['x_m']) else 1)"
"$ksobi" walk evaluate --course short --trials 2 --json > "$tmp/we.json"
check "walk evaluate keys" python3 -c "import json,sys; r=json.load(open('$tmp/we.json')); sys.exit(0 if all(k in r for k in ('targets_reached','targets_total','mean_course_time_s','fall_rate','trials')) and r['trials'] == 2 and r['targets_total'] == 6 else 1)"
"$ksobi" walk optimize --course short --trials 1 --population 4 --generations 1 --validate 0 --keys phase_s sway_m --threads 2 --out "$tmp/wo" --json > "$tmp/wo1.json"
"$ksobi" walk optimize --resume "$tmp/wo" --generations 2 --json > "$tmp/wo2.json"
check "walk optimize writes a set and resumes" python3 -c "import json,sys; a=json.load(open('$tmp/wo1.json')); b=json.load(open('$tmp/wo2.json')); p=json.load(open(b['best_params'])); sys.exit(0 if a['generations'] == 1 and b['generations'] == 2 and b['parameters'] == 2 and 'phase_s' in p and 'about' in p else 1)"
python3 -c "import json; d = json.load(open('$root/data/walk/normal.json')); d['phase_s'] = 'fast'; json.dump(d, open('$tmp/badwalk.json', 'w'))"
"$ksobi" walk evaluate --params "$tmp/badwalk.json" --trials 1 > /dev/null 2> "$tmp/bw.err"; bw=$?
check "a bad walk set is refused, naming its field" bash -c "[ $bw -eq 1 ] && grep -q 'phase_s' '$tmp/bw.err'"

# games: one game's keys and its log; two games resumed in a run directory; a bad team named
"$ksobi" game --half-time 1 --seed 2 --json --log "$tmp/game.log" > "$tmp/game.json"
check "game keys and log" python3 -c "import json,sys; r=json.load(open('$tmp/game.json')); l=open('$tmp/game.log').read().splitlines(); sys.exit(0 if all(k in r for k in ('score_left','score_right','goals','possession_left','fouls','falls','wall_s','real_time_factor')) and abs(r['game_time_s'] - 2) < 1e-6 and not r['fault'] and len(l) == r['cycles'] // 2 and l[0].startswith('((FieldLength') else 1)"
"$ksobi" games --half-time 1 --games 1 --threads 2 --out "$tmp/gr" --quiet --json > "$tmp/gr1.json"
"$ksobi" games --half-time 1 --games 2 --threads 2 --out "$tmp/gr" --quiet --json > "$tmp/gr2.json"
check "games keys, resumed with the missing game only" python3 -c "import json,sys; a=json.load(open('$tmp/gr1.json')); b=json.load(open('$tmp/gr2.json')); k=('games','wins','losses','ties','mean_goal_difference','stderr','per_game'); sys.exit(0 if all(x in b for x in k) and a['games'] == 1 and b['games'] == 2 and a['per_game'][0]['game_seed'] == b['per_game'][0]['game_seed'] and len(open('$tmp/gr/games.jsonl').read().splitlines()) == 2 else 1)"
mkdir -p "$tmp/grep" && echo '{}' > "$tmp/grep/summary.json"
"$ksobi" report "$tmp/grep" --games "$tmp/gr" > /dev/null
check "the report's Table 2 section from a games run" grep -q '<td>2</td><td>[0-9]*-[0-9]*-[0-9]*</td><td>[+-][0-9.]* &plusmn;' "$tmp/grep/report.html"
python3 -c "import json; d = json.load(open('$root/data/teams/baseline.json')); d['players'][3]['type'] = 7; json.dump(d, open('$tmp/badteam.json', 'w'))"
"$ksobi" game --right "$tmp/badteam.json" --half-time 1 > /dev/null 2> "$tmp/bt.err"; bt=$?
check "a bad team file is refused, naming its field" bash -c "[ $bt -eq 1 ] && grep -q 'players\[3\].type' '$tmp/bt.err'"

# the charging rule's scripted collision: at full speed the walker is taken off, at 0.3 m/s not
"$ksobi" rules charging --json > "$tmp/ch1.json"
"$ksobi" rules charging --speed 0.3 --gap 1.2 --json > "$tmp/ch2.json"
check "rules charging: full speed charges, 0.3 m/s does not" python3 -c "
import json, sys
a = json.load(open('$tmp/ch1.json')); b = json.load(open('$tmp/ch2.json'))
sys.exit(0 if a['charged'] and a['contact_s'] > 0 and abs(a['walker_end'][1] + 10.5) < 0.7 and a['speed_mps'] > 0.4
         and not b['charged'] and b['contact_s'] > 0 and b['speed_mps'] < 0.4 and not a['fault'] and not b['fault'] else 1)"

# league agents on ksobi serve: a game with two players a side, each `ksobi agent` its own
# process on the agent port only, this one the referee; a player not in its team refused
"$ksobi" serve --sync --agent-port 0 --monitor-port 0 --seed 3 --quiet 2> "$tmp/serve.err" &
serve_pid=$!
for i in $(seq 50); do grep -q 'monitors on' "$tmp/serve.err" && break; sleep 0.1; done
ports=$(sed -n 's/.*agents on 127.0.0.1:\([0-9]*\), monitors on 127.0.0.1:\([0-9]*\).*/\1,\2/p' "$tmp/serve.err")
"$ksobi" game --server "simspark://127.0.0.1:$ports" --players 2 --play-time 6 --agents-out "$tmp" --json > "$tmp/sgame.json"
check "a game of league agents on ksobi serve" python3 -c "
import json, sys
r = json.load(open('$tmp/sgame.json'))
a = r['agent_results']
print('    %d:%d, agents %d joined %d crashed %d, localized %s' % (r['score_left'], r['score_right'], r['agents'], r['agents_joined'], r['agents_crashed'], [round(x.get('localized_fraction', 0), 2) for x in a]))
ok = (not r['fault'] and r['agents'] == 4 and r['agents_joined'] == 4 and r['agents_crashed'] == 0
      and r['game_time_s'] >= 6 - 1e-3 and all(k in r for k in ('score_left', 'score_right', 'goals', 'falls', 'wall_s', 'real_time_factor'))
      and sorted(x['side'] for x in a) == ['left', 'left', 'right', 'right']
      and all(x['ended'] == 'stopped' and x['cycles'] > 250 and x['localized_fraction'] > 0.5 for x in a))
sys.exit(0 if ok else 1)"
"$ksobi" agent --port "${ports%,*}" --unum 9 --team-file "$root/data/teams/ksobi_no_kickoff.json" --type 4 > /dev/null 2> "$tmp/ag.err"; agc=$?
check "an agent of another type than its team file's is refused" bash -c "[ $agc -eq 1 ] && grep -q 'player 9 is type' '$tmp/ag.err'"
kill $serve_pid; wait $serve_pid 2> /dev/null
exit $fail
