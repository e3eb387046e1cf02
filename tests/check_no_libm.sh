#!/usr/bin/env bash
# Link guard: the core and Box2D must never call libm's transcendental functions, whose last
# ulp differs between glibc and Emscripten's musl (they would break native/web determinism).
# usage: check_no_libm.sh NM ARCHIVE...
set -u
nm_tool=$1
shift
bad=$("$nm_tool" -u "$@" 2>/dev/null | awk '{print $NF}' | sed 's/@.*//' |
      grep -E '^(sin|cos|tan|sincos|asin|acos|atan|atan2|sinh|cosh|tanh|exp|exp2|expm1|log|log2|log10|log1p|pow|cbrt|hypot)(f|l)?$' |
      sort -u)
if [ -n "$bad" ]; then
  echo "libm functions referenced by $*:"
  echo "$bad"
  exit 1
fi
echo "no libm transcendental calls in: $*"
