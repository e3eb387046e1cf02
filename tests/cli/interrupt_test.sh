#!/usr/bin/env bash
# Interruptions never wedge a run and never change its results: kgp run and kgp batch killed
# (SIGKILL) or interrupted (SIGINT, SIGTERM) at many moments — including while a file is being
# written, held open by KGP_TEST_WRITE_PAUSE_MS — and resumed, end with folders byte-identical to
# uninterrupted ones, with no temporary file left. Also: outputs to paths that are not regular
# files go straight through, and a full disk is reported with its reason.
# usage: interrupt_test.sh SOURCE_DIR KGP_COMMAND...
. "$(dirname "$0")/test_lib.sh" "$@"

temporaries() {  # temporaries DIR: the temporary files left anywhere in DIR
  find "$1" -name '.*.tmp-*' -o -name '*.tmp.*' 2>/dev/null
}

# Starts kgp ARGS with every write held for 300 ms, waits until the Nth temporary has appeared
# (counting each write once) and sends SIGNAL; returns once kgp has ended.
interrupt_in_write() {  # interrupt_in_write SIGNAL N DIR ARGS...
  local signal=$1 nth=$2 dir=$3
  shift 3
  KGP_TEST_WRITE_PAUSE_MS=300 "${kgp[@]}" "$@" >/dev/null 2>&1 &
  local pid=$! seen=0 last=""
  for _ in $(seq 1 1500); do
    local now
    now=$(temporaries "$dir" | head -1)
    if [ -n "$now" ] && [ "$now" != "$last" ]; then seen=$((seen + 1)); last=$now; fi
    [ "$seen" -ge "$nth" ] && break
    kill -0 $pid 2>/dev/null || break
    sleep 0.02
  done
  kill -s "$signal" $pid 2>/dev/null
  wait $pid 2>/dev/null
}

small=(--set evolution.population=12 --set evolution.snapshot_every=1 --generations 8 --quiet)

# --- kgp run, every method: SIGKILL inside writes, then resume
for method in tree linear adf ma arl; do
  exp=assets/experiments/obstacle_$method.json
  "${kgp[@]}" run "$exp" "${small[@]}" --out "$tmp/$method-whole" >/dev/null 2>&1
  dir=$tmp/$method-killed
  interrupt_in_write KILL 3 "$dir" run "$exp" "${small[@]}" --out "$dir"
  check "$method: SIGKILL inside a write leaves a temporary (the window is real)" $([ -n "$(temporaries "$dir")" ] && echo 0 || echo 1)
  for nth in 2 5; do interrupt_in_write KILL "$nth" "$dir" run --resume "$dir" --quiet; done
  run run --resume "$dir" --quiet
  check "$method: resume after kills inside writes exits 0" $(ok $rc)
  check "$method: ... with no temporary left" $([ -z "$(temporaries "$dir")" ] && echo 0 || echo 1)
  check "$method: ... and byte-identical outputs" $(diff -r "$tmp/$method-whole" "$dir" >/dev/null && echo 0 || echo 1)
done

# --- kgp run: SIGINT and SIGTERM wait for the write, leave no temporary, and resume exactly
for signal in INT TERM HUP; do
  dir=$tmp/sig-$signal
  interrupt_in_write "$signal" 4 "$dir" run assets/experiments/obstacle_tree.json "${small[@]}" --out "$dir"
  check "SIG$signal during a write leaves no temporary" $([ -z "$(temporaries "$dir")" ] && echo 0 || echo 1)
  check "SIG$signal during a write leaves complete files" $(for f in "$dir"/snapshots/*.json "$dir"/*.json; do
    [ -e "$f" ] || continue; node -e 'JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"))' "$f" || exit 1; done && echo 0 || echo 1)
  run run --resume "$dir" --quiet
  check "SIG$signal: resume gives byte-identical outputs" $([ $rc = 0 ] && diff -r "$tmp/tree-whole" "$dir" >/dev/null && echo 0 || echo 1)
done

# --- stray temporaries of any age are never taken for outputs
cp -r "$tmp/tree-whole" "$tmp/stray"
rm "$tmp/stray/snapshots/gen-000008.json" "$tmp/stray/best.json"
echo '{"truncated' >"$tmp/stray/snapshots/.gen-000008.json.tmp-4242"
echo '{"truncated' >"$tmp/stray/snapshots/gen-000009.json.tmp.4242"
echo 'generation,best' >"$tmp/stray/.stats.csv.tmp-17"
run run --resume "$tmp/stray" --quiet
check "resume ignores and removes stray temporaries" $([ $rc = 0 ] && [ -z "$(temporaries "$tmp/stray")" ] &&
  diff -r "$tmp/tree-whole" "$tmp/stray" >/dev/null && echo 0 || echo 1)

# --- kgp batch: SIGKILL and SIGINT inside writes, then the same command again
plan=(assets/experiments/obstacle_tree.json assets/experiments/obstacle_linear.json --seeds 2 --jobs 2
      --set evolution.population=12 --set evolution.snapshot_every=1 --generations 6 --quiet)
"${kgp[@]}" batch "${plan[@]}" --out "$tmp/batch-whole" >/dev/null 2>&1
interrupt_in_write KILL 3 "$tmp/batch" batch "${plan[@]}" --out "$tmp/batch"
interrupt_in_write INT 3 "$tmp/batch" batch "${plan[@]}" --out "$tmp/batch"
check "batch: SIGINT leaves no temporary" $([ -z "$(temporaries "$tmp/batch")" ] && echo 0 || echo 1)
interrupt_in_write KILL 6 "$tmp/batch" batch "${plan[@]}" --out "$tmp/batch"
run batch "${plan[@]}" --out "$tmp/batch"
check "batch: the same command after kills and SIGINT finishes" $(ok $rc)
check "batch: ... with byte-identical folders and no temporary" $([ -z "$(temporaries "$tmp/batch")" ] &&
  diff -r "$tmp/batch-whole" "$tmp/batch" >/dev/null && echo 0 || echo 1)
echo 'generation,best' >"$tmp/batch/obstacle_tree/seed-0/.stats.csv.tmp-4242"
echo '{"truncated' >"$tmp/batch/obstacle_tree/seed-1/snapshots/.gen-000006.json.tmp-4242"
run batch "${plan[@]}" --out "$tmp/batch"
check "batch: finished runs are skipped and lose what a killed writer left" $([ $rc = 0 ] && [ -z "$(temporaries "$tmp/batch")" ] &&
  diff -r "$tmp/batch-whole" "$tmp/batch" >/dev/null && echo 0 || echo 1)

# --- outputs that are not regular files
run sim --steps 50 --trace /dev/null
check "--trace /dev/null works and /dev/null stays a device" $([ $rc = 0 ] && [ -c /dev/null ] && echo 0 || echo 1)
: >"$tmp/target.csv"
ln -s "$tmp/target.csv" "$tmp/link.csv"
run sim --steps 50 --trace "$tmp/link.csv"
check "--trace through a symbolic link writes its target and keeps the link" $([ $rc = 0 ] && [ -L "$tmp/link.csv" ] &&
  head -1 "$tmp/target.csv" | grep -q '^step,robot' && echo 0 || echo 1)
mkfifo "$tmp/fifo"
cat "$tmp/fifo" >"$tmp/from-fifo" &
reader=$!
run sim --steps 50 --trace "$tmp/fifo"
wait $reader
check "--trace into a FIFO reaches its reader" $([ $rc = 0 ] && [ -p "$tmp/fifo" ] && [ "$(wc -l <"$tmp/from-fifo")" = 51 ] && echo 0 || echo 1)
if [ -c /dev/full ]; then
  run sim --steps 50 --trace /dev/full
  check "a full disk is reported with its reason" $([ $rc = 1 ] && grep -q "cannot write '/dev/full': No space left on device" <<<"$err" && echo 0 || echo 1)
fi

finish
