#!/usr/bin/env bash
# The layer guard catches what it guards against: a small tree with one violation of each
# rule must fail with a line naming each, and the same tree without them must pass.
# usage: check_layers_test.sh CHECK_LAYERS_SCRIPT
set -eu
check=${1:?usage: check_layers_test.sh CHECK_LAYERS_SCRIPT}
tree=$(mktemp -d)
trap 'rm -rf "$tree"' EXIT
mkdir -p "$tree"/core/{base,sim,gp,exp,viewer} "$tree"/core/sim/detail "$tree"/native/cli

cat > "$tree/core/sim/world.cpp" <<'EOF'
#include "core/sim/world.h"
#include "core/sim/detail/physics.h"
#include "core/base/rng.h"
#include <vector>
#include <box2d/box2d.h>
EOF
cat > "$tree/core/exp/run.cpp" <<'EOF'
#include "core/exp/run.h"
#include "core/gp/method.h"
#include "core/sim/world.h"
EOF
cat > "$tree/native/cli/main.cpp" <<'EOF'
#include <thread>
#include "core/exp/run.h"
EOF
out=$(bash "$check" "$tree") || { echo "a clean tree failed:"; echo "$out"; exit 1; }

cat >> "$tree/core/gp/tree.cpp" <<'EOF'
#include "core/sim/world.h"
EOF
cat >> "$tree/core/exp/run.cpp" <<'EOF'
#include "core/viewer/app.h"
#include "core/sim/detail/physics.h"
#include <filesystem>
EOF
cat >> "$tree/core/base/rng.cpp" <<'EOF'
#include <GLFW/glfw3.h>
#include "imgui.h"
EOF

if out=$(bash "$check" "$tree"); then
  echo "violations were not caught:"; echo "$out"; exit 1
fi
echo "$out"
expect() {
  grep -qF "$1" <<<"$out" || { echo "missing: $1"; exit 1; }
}
expect "core/gp/tree.cpp:1: includes core/sim/world.h: core/gp may include only"
expect "core/exp/run.cpp:4: includes core/viewer/app.h"
expect "core/exp/run.cpp:5: includes core/sim/detail/physics.h: detail/ headers are internal to core/sim"
expect "core/exp/run.cpp:6: includes <filesystem>"
expect "core/base/rng.cpp:1: includes <GLFW/glfw3.h>: a platform header"
expect "core/base/rng.cpp:2: includes imgui.h: Dear ImGui belongs"
expect "6 include(s) break the layers"
echo "the layer guard catches every kind of violation"
