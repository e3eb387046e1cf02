#!/usr/bin/env bash
# Desktop smoke test: kgp-gui opens an experiment under Xvfb, evolves a few generations, and
# its screenshot shows the world (arena floor, bricks, the evolved robot) and the panels; then
# it opens a run folder's stats.csv in the Results window, and refuses a damaged one.
# Usage: kgp_gui_smoke.sh SOURCE_DIR KGP_GUI   (KGP_SCREENSHOT_DIR keeps the PNG)
set -euo pipefail
src=$1 gui=$2
if ! command -v xvfb-run >/dev/null; then
  echo "xvfb-run not found (run scripts/setup)"; exit 1
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
shot="${KGP_SCREENSHOT_DIR:-$tmp}/kgp-gui.png"

xvfb-run -a -s "-screen 0 1440x900x24" \
  "$gui" "$src/assets/experiments/obstacle_tree.json" --generations 3 --screenshot "$shot" > "$tmp/state.json"

python3 - "$tmp/state.json" "$shot" <<'PY'
import json, struct, sys, zlib
state = json.load(open(sys.argv[1]))
assert state["generation"] == 3, state["generation"]
assert state["method"] == "tree" and len(state["robots"]) >= 1, state
data = open(sys.argv[2], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
pos, idat, width, height = 8, b"", 0, 0
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + n]
    if kind == b"IHDR":
        width, height = struct.unpack(">II", body[:8])
    elif kind == b"IDAT":
        idat += body
    pos += 12 + n
raw = zlib.decompress(idat)
stride = 1 + 4 * width
def count(rgb, tol=6):
    hits = 0
    for y in range(0, height, 2):
        row = raw[y * stride + 1:(y + 1) * stride]
        for x in range(0, width, 2):
            r, g, b = row[4 * x], row[4 * x + 1], row[4 * x + 2]
            if abs(r - rgb[0]) <= tol and abs(g - rgb[1]) <= tol and abs(b - rgb[2]) <= tol:
                hits += 1
    return hits
arena, brick, robot = count((236, 232, 222)), count((178, 74, 52)), count((60, 140, 90))
print(f"{width}x{height}: arena {arena}, brick {brick}, robot {robot} probe pixels")
assert width >= 800 and height >= 600
assert arena > 20000, "the arena floor is not drawn"
assert brick > 300, "no bricks drawn"
assert robot > 50, "the evolved robot is not drawn"
PY

# A run folder opens its stats.csv in the Results window; a damaged one is refused (exit 2).
mkdir -p "$tmp/run"
{
  echo "generation,best_fitness,avg_fitness,collisions,avg_size,avg_sc,avg_ec,entropy,adf_count,modules,function_set,epochs,rescues,nonfinite,behaviour"
  echo "0,10,1,5,20,20,20,1.5,0,3,0,0,0,0,0"
  echo "1,12,2,4,22,25,30,1.4,0,3.5,0,0,0,0,0"
} > "$tmp/run/stats.csv"
xvfb-run -a -s "-screen 0 1440x900x24" "$gui" "$tmp/run" --screenshot "$tmp/results.png" > "$tmp/results.json"
python3 - "$tmp/results.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["kind"] == "stats" and r["generations"] == 2, r
assert r["file"].endswith("/run/stats.csv"), r
assert "modules" in r["columns"] and "adf_count" not in r["columns"], r
PY
echo "generation,best_fitness" > "$tmp/run/stats.csv"
if xvfb-run -a -s "-screen 0 1440x900x24" "$gui" "$tmp/run" --screenshot "$tmp/bad.png" 2> "$tmp/bad.err"; then
  echo "a damaged stats.csv was accepted"; exit 1
fi
grep -q "run/stats.csv:1:1: not a kgp stats.csv header" "$tmp/bad.err" || { cat "$tmp/bad.err"; exit 1; }

echo "kgp-gui smoke test passed ($shot)"
