#!/usr/bin/env bash
# Layer guard: every #include in the program's sources must point at its own layer or one
# below (docs/architecture.md draws the layers). Three rules, checked on the text of the files:
#   1. a folder includes only the folders its layer may use (the table below);
#   2. a header in a detail/ folder is included only from the folder that owns it (and tests);
#   3. core/ includes no platform header: only the C++ standard library (no threads, clocks,
#      files or streams), nlohmann/json, Box2D and Eigen — and Dear ImGui in core/viewer and above.
# usage: check_layers.sh ROOT     (exit 0: clean; 1: violations, one per line)
set -u
root=${1:?usage: check_layers.sh ROOT}
cd "$root" || exit 2

find core shell native web cmake -type f \( -name '*.h' -o -name '*.cpp' \) 2>/dev/null | sort | awk '
BEGIN {
  # A layer and the folders its files may include, its own first.
  allowed["core/base"]    = "core/base"
  allowed["core/sim"]     = "core/sim core/base"
  allowed["core/fitness"] = "core/fitness core/base"
  allowed["core/gp"]      = "core/gp core/base"
  allowed["core/exp"]     = "core/exp core/sim core/fitness core/gp core/base"
  allowed["core/viewer"]  = "core/viewer core/exp core/sim core/fitness core/gp core/base"
  allowed["shell"]        = "shell core/viewer core/exp core/sim core/fitness core/gp core/base"
  allowed["native/cli"]   = "native/cli core/exp core/sim core/fitness core/gp core/base"
  allowed["native/gui"]   = "native/gui shell core/viewer core/exp core/sim core/fitness core/gp core/base"
  allowed["web"]          = "web shell core/viewer core/exp core/sim core/fitness core/gp core/base"
  allowed["cmake"]        = "core/base"
  imgui["core/viewer"] = imgui["shell"] = imgui["native/gui"] = imgui["web"] = 1
  # Standard headers the core must not use: threads, clocks, files and streams belong to the
  # shells (the core is deterministic and reads no files).
  forbidden = "^(filesystem|thread|mutex|shared_mutex|condition_variable|future|chrono|ctime|fstream|iostream|csignal)$"
  violations = 0
}

# The layer of a path: core/X, native/X, or its first folder.
function layer_of(path,   parts, n) {
  n = split(path, parts, "/")
  if ((parts[1] == "core" || parts[1] == "native") && n > 2) return parts[1] "/" parts[2]
  return parts[1]
}

function report(message) {
  print message
  violations++
}

function may_include(layer, target,   list, n, i) {
  n = split(allowed[layer], list, " ")
  for (i = 1; i <= n; i++) if (list[i] == target) return 1
  return 0
}

function check_quoted(file, line, layer, target,   target_layer, owner) {
  if (target ~ /^(core|shell|native|web)\//) {
    target_layer = layer_of(target)
    if (!may_include(layer, target_layer))
      report(file ":" line ": includes " target ": " layer " may include only " allowed[layer])
    if (target ~ /\/detail\//) {
      owner = target
      sub(/\/detail\/.*/, "", owner)
      if (index(file, owner "/") != 1) report(file ":" line ": includes " target ": detail/ headers are internal to " owner)
    }
  } else if (target ~ /^(imgui|imgui_internal)\.h$|^misc\/cpp\/|^backends\//) {
    if (!(layer in imgui)) report(file ":" line ": includes " target ": Dear ImGui belongs to core/viewer and the shells")
  } else if (layer ~ /^core\//) {
    report(file ":" line ": includes \"" target "\": not a header of the project")
  }
}

function check_angled(file, line, layer, target) {
  if (layer !~ /^core\//) return
  if (target ~ /^(nlohmann|box2d|Eigen)\//) return
  if (target ~ /\// || target ~ /\.h$/) report(file ":" line ": includes <" target ">: a platform header in the portable core")
  else if (target ~ forbidden) report(file ":" line ": includes <" target ">: not in the core (threads, clocks, files and streams are the shells\x27)")
}

{
  file = $0
  layer = layer_of(file)
  if (!(layer in allowed)) next
  line = 0
  while ((getline text < file) > 0) {
    line++
    if (text !~ /^[ \t]*#[ \t]*include/) continue
    sub(/^[ \t]*#[ \t]*include[ \t]*/, "", text)
    if (match(text, /^"[^"]*"/)) check_quoted(file, line, layer, substr(text, 2, RLENGTH - 2))
    else if (match(text, /^<[^>]*>/)) check_angled(file, line, layer, substr(text, 2, RLENGTH - 2))
  }
  close(file)
}

END {
  if (violations > 0) {
    print violations " include(s) break the layers (docs/architecture.md)"
    exit 1
  }
  print "every include respects the layers"
}'
