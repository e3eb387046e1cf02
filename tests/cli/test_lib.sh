# Shared by the command-line test scripts. Source it with the script's arguments:
#   . "$(dirname "$0")/test_lib.sh" "$@"     (SOURCE_DIR KGP_COMMAND...)
# It enters SOURCE_DIR, sets kgp (the command as an array) and tmp (removed on exit), and
# defines check, run, ok and kill_once_written; finish() prints the tally and sets the exit status.
set -u
src=$(cd "$1" && pwd)
shift
kgp=("$@")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$src" || exit 1

passed=0
failed=0
check() {  # check NAME CONDITION-EXIT-CODE
  if [ "$2" = 0 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAILED: $1"; fi
}
run() {  # run ARGS... -> sets out, err, rc
  "${kgp[@]}" "$@" >"$tmp/out" 2>"$tmp/err"
  rc=$?
  out=$(cat "$tmp/out")
  err=$(cat "$tmp/err")
}
ok() { [ "$1" = 0 ] && echo 0 || echo 1; }
kill_once_written() {  # kill_once_written FILE ARGS...: runs kgp ARGS, SIGKILLs it once FILE exists (or after 12 s)
  local file=$1
  shift
  "${kgp[@]}" "$@" >/dev/null 2>&1 &
  local pid=$!
  for _ in $(seq 1 600); do [ -e "$file" ] && break; sleep 0.02; done
  kill -9 $pid 2>/dev/null
  wait $pid 2>/dev/null
}
finish() {
  echo "$passed passed, $failed failed"
  [ "$failed" = 0 ]
}
