#!/usr/bin/env bash
# Command-line tests of kgp, run against the native binary and against the WebAssembly build
# under node alike (the golden state hash must match in both).
# usage: cli_test.sh SOURCE_DIR KGP_COMMAND...   e.g. cli_test.sh . build/native/kgp
. "$(dirname "$0")/test_lib.sh" "$@"

# --- help and usage errors
run --help
check "kgp --help exits 0" $([ $rc = 0 ] && echo 0 || echo 1)
check "kgp --help lists sim" $(grep -q "sim" <<<"$out" && echo 0 || echo 1)
run no-such-command
check "unknown command exits 2" $([ $rc = 2 ] && echo 0 || echo 1)
run sim --help
check "kgp sim --help" $([ $rc = 0 ] && grep -q -- "--trace" <<<"$out" && echo 0 || echo 1)
run sim --world assets/worlds/default.json --steps lots
check "bad --steps exits 2 naming the option" $([ $rc = 2 ] && grep -q -- "--steps" <<<"$err" && echo 0 || echo 1)
run sim --world assets/worlds/default.json --bogus
check "unknown option exits 2" $([ $rc = 2 ] && grep -q "unknown argument '--bogus'" <<<"$err" && echo 0 || echo 1)

# --- kgp sim: the golden run (same hash natively and in WebAssembly)
run sim --world assets/worlds/default.json --steps 3000 --seed 7 --json
check "kgp sim --json exits 0" $([ $rc = 0 ] && echo 0 || echo 1)
check "kgp sim golden state hash" $(grep -q '"state_hash":"0e027aba3b587949"' <<<"$out" && echo 0 || echo 1)
run sim --world assets/worlds/default.json --steps 3000 --seed 7
check "kgp sim text summary" $(grep -q "robot 0 (braitenberg): distance" <<<"$out" && echo 0 || echo 1)

# --- the Braitenberg avoider drives around for 20 000 steps with collisions in under 1 % of steps
run sim --world assets/worlds/default.json --steps 20000 --json
fraction=$(sed -n 's/.*"collision_fraction":\([0-9.e-]*\).*/\1/p' <<<"$out")
check "braitenberg collisions under 1 % (got $fraction)" $(awk -v f="$fraction" 'BEGIN{exit !(f != "" && f < 0.01)}' && echo 0 || echo 1)

# --- trace output
run sim --world assets/worlds/default.json --steps 10 --controller constant:5,5 --trace "$tmp/trace.csv"
check "trace has a header and 10 rows" $([ "$(wc -l <"$tmp/trace.csv")" = 11 ] && head -1 "$tmp/trace.csv" | grep -q "^step,robot,x,y" && echo 0 || echo 1)
run sim --world assets/worlds/default.json --controller constant:5
check "bad constant controller exits 2" $([ $rc = 2 ] && grep -q "constant:LEFT,RIGHT" <<<"$err" && echo 0 || echo 1)

# --- bad world files: located message, exit 2, no output written
printf '{"kgp": "world/1", "size": [1000, 1000],}' >"$tmp/bad.json"
run sim --world "$tmp/bad.json" --trace "$tmp/never.csv"
check "malformed world exits 2 with line:col" $([ $rc = 2 ] && grep -q "bad.json:1:41: invalid JSON" <<<"$err" && echo 0 || echo 1)
check "no trace written on bad input" $([ ! -e "$tmp/never.csv" ] && echo 0 || echo 1)
printf '{"kgp": "world/1", "objects": [{"type": "brick", "pos": [1, 2], "colour": "red"}]}' >"$tmp/typo.json"
run sim --world "$tmp/typo.json"
check "unknown key names its path" $([ $rc = 2 ] && grep -q "/objects/0/colour: unknown key 'colour'" <<<"$err" && echo 0 || echo 1)
run sim --world "$tmp/missing.json"
check "missing world file exits 2" $([ $rc = 2 ] && grep -q "missing.json" <<<"$err" && echo 0 || echo 1)

# --- kgp sensors
printf '{"kgp": "world/1", "robots": [{"pos": [500, 500], "heading": 0}]}' >"$tmp/empty.json"
run sensors --world "$tmp/empty.json" --pose 952.5,500,0 --no-noise --json
check "sensors facing a wall at 20 mm" $([ $rc = 0 ] && grep -q '"ir":\[0,81,885,885,81,0,0,0\]' <<<"$out" && echo 0 || echo 1)
run sensors --world "$tmp/empty.json" --robot 3
check "sensors --robot out of range exits 2" $([ $rc = 2 ] && echo 0 || echo 1)
run sensors --world "$tmp/empty.json" --pose 1,2
check "sensors bad --pose exits 2" $([ $rc = 2 ] && grep -q "X,Y,HEADING" <<<"$err" && echo 0 || echo 1)

# --- kgp import-world
run import-world tests/sim/fixtures/classic_b.world -o "$tmp/classic.json"
check "import-world exits 0" $([ $rc = 0 ] && echo 0 || echo 1)
run sim --world "$tmp/classic.json" --steps 100 --json
check "imported world simulates" $([ $rc = 0 ] && echo 0 || echo 1)
printf 'not\na\nclassic\nworld\n' >"$tmp/short.world"
run import-world "$tmp/short.world" -o "$tmp/short.json"
check "bad classic world exits 2" $([ $rc = 2 ] && grep -q "7-line header" <<<"$err" && [ ! -e "$tmp/short.json" ] && echo 0 || echo 1)

# --- kgp run: outputs, determinism, resume after a kill, bad experiments
small=(--set evolution.population=20 --set evolution.snapshot_every=2 --generations 6 --quiet)
run run assets/experiments/obstacle_tree.json "${small[@]}" --out "$tmp/runA"
check "kgp run exits 0" $([ $rc = 0 ] && echo 0 || echo 1)
for f in experiment.json stats.csv stats.json best.json snapshots/gen-000002.json snapshots/gen-000006.json; do
  check "kgp run wrote $f" $([ -s "$tmp/runA/$f" ] && echo 0 || echo 1)
done
check "stats.csv has a header and 6 rows" $([ "$(wc -l <"$tmp/runA/stats.csv")" = 7 ] &&
  head -1 "$tmp/runA/stats.csv" | grep -q "^generation,best_fitness,avg_fitness,collisions,avg_size,avg_sc,avg_ec,entropy" && echo 0 || echo 1)
run run assets/experiments/obstacle_tree.json "${small[@]}" --out "$tmp/runB"
check "the same experiment and seed give the same files" $(diff -r "$tmp/runA" "$tmp/runB" >/dev/null && echo 0 || echo 1)
run run assets/experiments/obstacle_tree.json "${small[@]}" --out "$tmp/runA"
check "a folder holding a run is not overwritten" $([ $rc = 2 ] && grep -q "already holds a run" <<<"$err" && echo 0 || echo 1)
run run "$tmp/runA/experiment.json" --quiet --out "$tmp/runC"
check "the resolved experiment re-runs to the same statistics" $(cmp -s "$tmp/runA/stats.csv" "$tmp/runC/stats.csv" && echo 0 || echo 1)

long=(--set evolution.snapshot_every=1 --generations 40 --quiet)
"${kgp[@]}" run assets/experiments/wall_tree.json "${long[@]}" --out "$tmp/whole" >/dev/null 2>&1
kill_once_written "$tmp/killed/snapshots/gen-000003.json" run assets/experiments/wall_tree.json "${long[@]}" --out "$tmp/killed"
run run --resume "$tmp/killed" --quiet
check "resume after a kill exits 0" $([ $rc = 0 ] && echo 0 || echo 1)
check "resume after a kill gives byte-identical outputs" $(diff -r "$tmp/whole" "$tmp/killed" >/dev/null && echo 0 || echo 1)

# A corrupted newest snapshot: exit 2, the file and the field on stderr, the run folder untouched.
listing() { (cd "$1" && find . -type f | sort | xargs sha256sum); }
cp -r "$tmp/runA" "$tmp/corrupt"
snap="$tmp/corrupt/snapshots/gen-000006.json"
cp "$snap" "$tmp/good-snapshot.json"
sed -i 's|^  "kgp": "snapshot/1"|  "kgp": 5|' "$snap"
before=$(listing "$tmp/corrupt")
run run --resume "$tmp/corrupt" --quiet
check "resume from a snapshot whose kgp is 5 exits 2 naming the file and the field" $([ $rc = 2 ] &&
  grep -qF "$snap: /kgp: expected a string, found a number" <<<"$err" && echo 0 || echo 1)
check "resume from a snapshot whose kgp is 5 leaves the run folder byte-identical" $([ "$(listing "$tmp/corrupt")" = "$before" ] && echo 0 || echo 1)
# Keep the first 10 of the 20 program texts (one per line in the snapshot's layout).
awk '/"population": \[/ { print; inside = 1; n = 0; next }
     inside && /^ *\]/ { inside = 0 }
     inside { if (++n < 10) print; else if (n == 10) { sub(/,$/, ""); print }; next }
     { print }' "$tmp/good-snapshot.json" >"$snap"
before=$(listing "$tmp/corrupt")
run run --resume "$tmp/corrupt" --quiet
check "resume from a snapshot with half the population exits 2 naming the file and the field" $([ $rc = 2 ] &&
  grep -qF "$snap: /evolution/method/population: expected 20 program texts (evolution.population), found 10" <<<"$err" &&
  echo 0 || echo 1)
check "resume from a snapshot with half the population leaves the run folder byte-identical" $([ "$(listing "$tmp/corrupt")" = "$before" ] && echo 0 || echo 1)

printf '{"kgp": "experiment/1", "world": "../worlds/obstacle_arena.json", "task": {"fitness": "../fitness/obstacle_avoidance.fit"}, "evolution": {"populaton": 10}}' >assets/experiments/.bad-test.json
run run assets/experiments/.bad-test.json --out "$tmp/never"
rm -f assets/experiments/.bad-test.json
check "bad experiment exits 2 with a located error" $([ $rc = 2 ] && grep -q "/evolution/populaton: unknown key 'populaton'" <<<"$err" && echo 0 || echo 1)
check "bad experiment leaves no output folder" $([ ! -e "$tmp/never" ] && echo 0 || echo 1)
run run assets/experiments/obstacle_tree.json --set method.max_depht=3 --out "$tmp/never"
check "bad method parameter exits 2" $([ $rc = 2 ] && grep -q "/method/max_depht" <<<"$err" && [ ! -e "$tmp/never" ] && echo 0 || echo 1)

# --- kgp eval
run eval --controller "$tmp/runA/best.json" --world assets/worlds/obstacle_test.json --steps 500 --task assets/fitness/obstacle_avoidance.fit --json
check "kgp eval runs an evolved controller" $([ $rc = 0 ] && grep -q '"mean_fitness"' <<<"$out" && grep -q '"distance_mm"' <<<"$out" && echo 0 || echo 1)
run eval --controller braitenberg --world assets/worlds/obstacle_test.json --steps 500
check "kgp eval runs a built-in controller" $([ $rc = 0 ] && grep -q "robot 0 (braitenberg)" <<<"$out" && echo 0 || echo 1)
printf '{"kgp": "controller/1", "method": "tree", "program": "(m1 (Add s0"}' >"$tmp/broken.json"
run eval --controller "$tmp/broken.json" --world assets/worlds/obstacle_test.json
check "a broken controller program exits 2" $([ $rc = 2 ] && grep -q "broken.json" <<<"$err" && echo 0 || echo 1)

# --- the CLI reference is the commands' own help
scripts/gen-cli-doc "${kgp[*]}" "$tmp/cli.md" >/dev/null
check "docs/cli.md is up to date (scripts/gen-cli-doc)" $(diff -q docs/cli.md "$tmp/cli.md" >/dev/null && echo 0 || echo 1)

# --- kgp eval --classify (docs/behaviour.md)
run eval --controller constant:10,10 --world assets/worlds/obstacle_test.json --classify obstacle
check "eval --classify: driving blind is Type 1" $([ $rc = 0 ] && grep -q "behaviour (obstacle): Type 1, blind" <<<"$out" && echo 0 || echo 1)
run eval --controller braitenberg --world assets/worlds/obstacle_test.json --classify obstacle --json
check "eval --classify --json: the Braitenberg avoider is Type 3, with its metrics" $([ $rc = 0 ] && grep -q '"behaviour":{' <<<"$out" && grep -q '"type":3' <<<"$out" && grep -q '"ir_sensitivity"' <<<"$out" && echo 0 || echo 1)
run eval --controller "$tmp/runA/best.json" --world assets/worlds/corridor_test.json --steps 500 --classify wall
check "eval --classify classifies an evolved controller" $([ $rc = 0 ] && grep -Eq "behaviour \(wall\): Type [123]," <<<"$out" && grep -q "sensing: IR changes" <<<"$out" && echo 0 || echo 1)
run eval --controller braitenberg --world assets/worlds/obstacle_test.json --classify walls
check "eval --classify with an unknown task exits 2" $([ $rc = 2 ] && grep -q "expected obstacle, wall, light or none, found 'walls'" <<<"$err" && echo 0 || echo 1)

finish
