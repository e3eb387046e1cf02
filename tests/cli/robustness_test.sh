#!/usr/bin/env bash
# Command-line tests of bad input as a determined tester writes it: bytes that are not UTF-8,
# errors inside inline scripts, numbers out of range, plan entries, repeated keys, folders that
# are not runs. Each must exit 2 (or 0 where the input is fine) with a message naming the file,
# the place and the problem in our words, and leave no output behind.
# usage: robustness_test.sh SOURCE_DIR KGP_COMMAND...   e.g. robustness_test.sh . build/native/kgp
. "$(dirname "$0")/test_lib.sh" "$@"

no_library_text() { ! grep -q "json.exception\|terminate called\|what()" <<<"$err"; }
has() { grep -qF -- "$1" <<<"$err"; }

world="$src/assets/worlds/obstacle_arena.json"
small=(--set evolution.population=4 --set evolution.tournament=4 --set evolution.generations=1 --quiet)
printf 'm1 + m2\n' >"$tmp/good.fit"
printf '{"kgp": "experiment/1", "world": "%s", "task": {"fitness": "good.fit"}}' "$world" >"$tmp/good.json"

# --- bytes that are not UTF-8
printf 'param alpha = 1; # caf\xff\nm1 + m2 + alpha\n' >"$tmp/latin.fit"
run fitness check "$tmp/latin.fit"
check "fitness check: a comment that is not UTF-8 exits 2" $([ $rc = 2 ] &&
  has "latin.fit:1:23: a byte that is not UTF-8 (0xFF) in a comment"; ok $?)
printf '{"kgp": "experiment/1", "world": "%s", "task": {"fitness": "latin.fit"}}' "$world" >"$tmp/latin.json"
run run "$tmp/latin.json" "${small[@]}" --out "$tmp/latin-run"
check "run: such a script exits 2 and leaves no folder" $([ $rc = 2 ] && has "latin.fit:1:23: a byte that is not UTF-8" &&
  no_library_text && [ ! -e "$tmp/latin-run" ]; ok $?)
# node hands kgp.js its arguments and file names decoded as UTF-8 (a bad byte arrives as U+FFFD),
# so raw bytes in arguments and paths reach only the native kgp.
native=1
[ "$(basename "${kgp[0]}")" = node ] && native=0
if [ $native = 1 ]; then
  run run "$tmp/good.json" "${small[@]}" --set $'name=caf\xe9' --out "$tmp/set-run"
  check "run: a --set value that is not UTF-8 exits 2" $([ $rc = 2 ] &&
    has 'kgp run: --set name=caf\xE9: a byte that is not UTF-8 (0xE9) at column 9' && no_library_text &&
    [ ! -e "$tmp/set-run" ]; ok $?)
  run batch "$tmp/good.json" --seeds 1 "${small[@]}" --set $'name=caf\xe9' --out "$tmp/set-batch"
  check "batch: a --set value that is not UTF-8 exits 2" $([ $rc = 2 ] &&
    has 'kgp batch: --set name=caf\xE9: a byte that is not UTF-8 (0xE9) at column 9' && no_library_text &&
    [ ! -e "$tmp/set-batch" ]; ok $?)
fi
printf '{"kgp": "world/1",\n "name": "caf\xe9"}' >"$tmp/latin-world.json"
run sim --world "$tmp/latin-world.json" --steps 1
check "a JSON file that is not UTF-8 is located" $([ $rc = 2 ] &&
  has "latin-world.json:2:14: invalid JSON: a byte that is not UTF-8 (0xE9)"; ok $?)
run run "$tmp/good.json" "${small[@]}" --out "$tmp/r"
check "a small run for the report" $([ $rc = 0 ]; ok $?)
if [ $native = 1 ]; then
  latin=$tmp/$'caf\xe9'
  mkdir -p "$latin" && cp -r "$tmp/r" "$latin/run"
  run report "$latin/run" -o "$tmp/rep/r.html" --quiet
  check "report: a folder name that is not UTF-8 is shown escaped" $([ $rc = 0 ] && no_library_text &&
    grep -qF 'caf\\xE9/run' "$tmp/rep/summary.json" && grep -qF 'caf\xE9/run' "$tmp/rep/r.html"; ok $?)
fi

# --- errors inside an inline script: the experiment file, /task/source, the script's position
printf '{"kgp": "experiment/1", "world": "%s",\n "task": {"source": "let a = 1;\\nm1 + m2 * q + a"}}' "$world" >"$tmp/inline.json"
run run "$tmp/inline.json" "${small[@]}" --out "$tmp/inline-run"
check "an inline script's error names the file and /task/source" $([ $rc = 2 ] &&
  has "inline.json: /task/source: line 2, column 11: unknown name 'q'" && ! has "(task.source)" &&
  ! grep -q '"task"' <<<"$err" && [ ! -e "$tmp/inline-run" ]; ok $?)
printf 'let a = 1;\nm1 + m2 * q + a\n' >"$tmp/q.fit"
printf '{"kgp": "experiment/1", "world": "%s",\n "task": {"fitness": "q.fit"}}' "$world" >"$tmp/q.json"
run run "$tmp/q.json" "${small[@]}" --out "$tmp/q-run"
check "a script file's error quotes the script's line" $([ $rc = 2 ] && has "q.fit:2:11: unknown name 'q'" &&
  has "  m1 + m2 * q + a" && ! grep -q '"task"' <<<"$err"; ok $?)
printf '{"kgp": "experiment/1", "world": "%s",\n "task": {"source": "let z = m1 - m1;\\n1 / z"}}' "$world" >"$tmp/inf.json"
run run "$tmp/inf.json" "${small[@]}" --out "$tmp/inf-run"
check "a non-finite fitness of an inline script is located in it" $([ $rc = 0 ] &&
  has "inf.json: warning: /task/source: line 2, column 3: fitness is inf" && has "  1 / z" && ! has "(task.source)"; ok $?)

# --- our words for numbers and I/O errors
printf '{"kgp": "world/1",\n "size": [1e309, 1000]}' >"$tmp/huge.json"
run sim --world "$tmp/huge.json" --steps 1
check "a number too large for a double is ours to describe" $([ $rc = 2 ] &&
  has "huge.json:2:11: invalid JSON: number 1e309 is too large (the largest magnitude is about 1.8e308)" && no_library_text; ok $?)
run run "$tmp/good.json" "${small[@]}" --set evolution.population=1e20 --out "$tmp/never"
check "a whole number out of range is not 'a fraction'" $([ $rc = 2 ] &&
  has "good.json: /evolution/population: value 1e+20 is out of range [4, 100000]"; ok $?)
run run "$tmp/good.json" "${small[@]}" --set seed=18446744073709551616 --out "$tmp/never"
check "a seed of 2^64 is out of range, not negative" $([ $rc = 2 ] &&
  has "good.json: /seed: value 1.8446744073709552e+19 is out of range [0, 18446744073709551615]"; ok $?)
run run "$tmp/good.json" "${small[@]}" --set evolution.rescue.distance=-2 --out "$tmp/never"
check "ranges print whole numbers as such" $([ $rc = 2 ] &&
  has "good.json: /evolution/rescue/distance: value -2 is out of range [0, 100000]"; ok $?)
run sim --world "$tmp" --steps 1
check "a folder read as a file says why" $([ $rc = 2 ] && has "'$tmp': Is a directory"; ok $?)
run report "$tmp/r" -o "$tmp/rep2/r.html"
check "report: an all-zero behaviour column is 'no generation classified'" $([ $rc = 0 ] &&
  grep -q "behaviour unknown for 1 runs (no generation was classified" <<<"$out" && ! grep -q "no behaviour column" <<<"$out"; ok $?)
check "the run folder was never touched by the failed runs" $([ ! -e "$tmp/never" ]; ok $?)

# --- plan errors point at the plan
cat >"$tmp/plan.json" <<JSON
{"kgp": "study/1", "tasks": ["obstacle", "wall"], "methods": ["tree", "linear"], "seeds": 1,
 "experiment_folder": "$src/assets/experiments", "settings": ["evolution.generations=1", "a=1"]}
JSON
run batch "$tmp/plan.json" --quiet --out "$tmp/plan-out"
check "a bad plan setting is the plan's, once" $([ $rc = 2 ] && has "plan.json: /settings/1: unknown key 'a'" &&
  [ "$(grep -c "unknown key 'a'" <<<"$err")" = 1 ] && ! has "obstacle_tree.json" && [ ! -e "$tmp/plan-out" ]; ok $?)
cat >"$tmp/plan2.json" <<JSON
{"kgp": "study/1", "tasks": ["obstacle", "nosuch"], "methods": ["tree"], "seeds": 1,
 "experiment_folder": "$src/assets/experiments"}
JSON
run batch "$tmp/plan2.json" --quiet --out "$tmp/plan-out"
check "a task's missing file is located at /tasks/N" $([ $rc = 2 ] &&
  has "plan2.json: /tasks/1: cannot open '$src/assets/experiments/nosuch_tree.json'" && [ ! -e "$tmp/plan-out" ]; ok $?)

# --- accepted silently before: repeated keys, foreign --out folders, --list with a bad selection
printf '{"kgp": "world/1", "size": [1000, 1000],\n "size": [500, 500]}' >"$tmp/twice.json"
run sim --world "$tmp/twice.json" --steps 1
check "a repeated key is an error at its second occurrence" $([ $rc = 2 ] &&
  has "twice.json:2:2: key 'size' appears twice in this object (first at line 1, column 20)"; ok $?)
mkdir -p "$tmp/busy" && echo keep >"$tmp/busy/notes.txt"
run run "$tmp/good.json" "${small[@]}" --out "$tmp/busy"
check "run: a non-empty folder that is not a run is refused" $([ $rc = 2 ] && has "'$tmp/busy' is not empty and holds no run" &&
  [ "$(ls "$tmp/busy")" = notes.txt ]; ok $?)
mkdir -p "$tmp/empty"
run run "$tmp/good.json" "${small[@]}" --out "$tmp/empty"
check "run: an empty folder is fine" $([ $rc = 0 ] && [ -s "$tmp/empty/best.json" ]; ok $?)
run batch "$tmp/plan2.json" --list --shard 9/2
check "batch --list checks --shard" $([ $rc = 2 ] && has "--shard: expected I/N" && [ -z "$out" ]; ok $?)
run batch "$tmp/plan2.json" --list --only 99
check "batch --list checks --only" $([ $rc = 2 ] && has "--only: expected indices like 3,5-9 in [0, 1], found '99'"; ok $?)
run batch "$tmp/plan2.json" --list --only 1
check "batch --list lists the selection" $([ $rc = 0 ] && grep -q "^1 nosuch_tree/seed-0 " <<<"$out" &&
  grep -q "^1 of 2 runs selected$" <<<"$out"; ok $?)
run batch "$tmp/good.json" --seeds 1 "${small[@]}" --out "$tmp/b"
check "a small batch for the report" $([ $rc = 0 ]; ok $?)
sed 's/"index": 0/"index": "0"/' "$tmp/b/batch.json" >"$tmp/b/batch.edited" && mv "$tmp/b/batch.edited" "$tmp/b/batch.json"
run report "$tmp/b" -o "$tmp/rep3/r.html"
check "report: a batch.json field of the wrong type is located" $([ $rc = 2 ] &&
  has "batch.json: /runs/0/index: expected an integer, found a string" && [ ! -e "$tmp/rep3" ]; ok $?)

# --- work without bound: counts past their limits are refused before any work
python3 - "$tmp" <<'PY'
import json, sys
tmp = sys.argv[1]
stacked = {"kgp": "world/1", "robots": [{"pos": [500, 500]}] * 3000}
json.dump(stacked, open(tmp + "/stacked.json", "w"))
fast = {"kgp": "world/1", "step_ms": 1000, "khepera": {"speed_per_unit": 1000, "max_command": 127}}
json.dump(fast, open(tmp + "/fast.json", "w"))
wide = "(defun F (" + " ".join("ARG%d" % i for i in range(256)) + ") (Add ARG0 ARG1))\n"
wide += "(m1 (F" + " s0" * 256 + "))\n(m2 s0)\n"
many = "".join("(defun F%d (ARG0) ARG0)\n" % i for i in range(20000)) + "(m1 s0)\n(m2 s0)\n"
for name, program in (("wide", wide), ("many", many)):
    json.dump({"kgp": "controller/1", "method": "ma", "program": program}, open(tmp + "/" + name + ".json", "w"))
PY
run sim --world "$tmp/stacked.json" --steps 10
check "sim: 3000 robots are refused at once" $([ $rc = 2 ] && has "stacked.json: /robots: 3000 robots: a world holds at most 100"; ok $?)
run sim --world "$tmp/fast.json" --steps 10
check "sim: robots that would drive a metre per step are refused" $([ $rc = 2 ] &&
  has "fast.json: /khepera/speed_per_unit: at full speed a robot would move 127000 mm in one control step"; ok $?)
run eval --controller "$tmp/wide.json" --world "$world" --steps 5
check "eval: a definition of 256 parameters is located in the program text" $([ $rc = 2 ] &&
  has "wide.json: /program: line 1, column 1686: too many parameters: a function takes at most 255" && no_library_text; ok $?)
run eval --controller "$tmp/many.json" --world "$world" --steps 5
check "eval: 20000 definitions are refused" $([ $rc = 2 ] &&
  has "many.json: /program: line 257, column 1: more than 256 function definitions (the limit of a program text)"; ok $?)

# --- import-world writes only worlds kgp accepts
classic="$src/tests/sim/fixtures/classic_b.world"
sed '$s/.*/2, 1250, 750, 0, 0/' "$classic" >"$tmp/outside.world"
run import-world "$tmp/outside.world" -o "$tmp/outside.json"
check "import-world: an object outside the arena is located and nothing is written" $([ $rc = 2 ] &&
  has "outside.world:510:4: the object's centre (1250, 750) lies outside the 1000 x 1000 arena" && [ ! -e "$tmp/outside.json" ]; ok $?)
sed '$s/.*/2, 250, 750, 100000, 0/' "$classic" >"$tmp/turned.world"
run import-world "$tmp/turned.world" -o "$tmp/turned.json"
check "import-world: a huge angle is a rotation" $([ $rc = 0 ]; ok $?)
run sim --world "$tmp/turned.json" --steps 5
check "import-world: kgp sim accepts what it wrote" $([ $rc = 0 ]; ok $?)

finish
