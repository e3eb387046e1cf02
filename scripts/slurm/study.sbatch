#!/usr/bin/env bash
#SBATCH --job-name=kgp-study
#SBATCH --cpus-per-task=1
#SBATCH --ntasks=1
# A study on a Slurm cluster: a job array whose tasks each run one shard of `kgp batch`, then a
# report job that starts only when every shard succeeded (afterok).
#
# On a login node (submits both jobs and prints their ids):
#   scripts/slurm/study.sbatch PLAN.json OUT [SHARDS [kgp batch options...]]
# or the array alone:
#   sbatch --array=0-7 scripts/slurm/study.sbatch PLAN.json OUT [kgp batch options...]
#
# SHARDS defaults to 8. The runs' results do not depend on SHARDS or on --cpus-per-task (each
# shard uses that many worker threads). Resubmitting the same command continues a batch:
# finished runs are skipped. Environment:
#   KGP              the kgp executable (default: kgp on PATH, else this checkout's build/native/kgp)
#   KGP_SBATCH_ARGS  extra sbatch options for both jobs, e.g. "--partition=short --time=4:00:00"
#   KGP_CPUS         --cpus-per-task of the array tasks (default 1)
#   KGP_NO_REPORT=1  submit the array only (also when this kgp has no `report` command)
# Logs go to OUT/logs/.
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: $0 PLAN.json OUT [SHARDS [kgp batch options...]]" >&2
  exit 2
fi
plan=$1
out=$2
shift 2

if [ -z "${SLURM_JOB_ID:-}" ]; then
  # --- submit mode
  shards=8
  if [ $# -gt 0 ] && [[ $1 =~ ^[0-9]+$ ]]; then shards=$1; shift; fi
  here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
  if [ -z "${KGP:-}" ]; then
    KGP=$(command -v kgp || true)
    [ -n "$KGP" ] || KGP="$here/../../build/native/kgp"
  fi
  KGP=$(cd "$(dirname "$KGP")" && pwd)/$(basename "$KGP")
  [ -x "$KGP" ] || { echo "$0: kgp not found (set KGP)" >&2; exit 2; }
  # Check the plan before anything is queued (exit 2 with a located message on a bad plan).
  "$KGP" batch "$plan" --out "$out" --list "$@" >/dev/null
  mkdir -p "$out/logs"
  # shellcheck disable=SC2086
  array=$(sbatch --parsable ${KGP_SBATCH_ARGS:-} --array=0-$((shards - 1)) --cpus-per-task="${KGP_CPUS:-1}" \
    --output="$out/logs/shard-%A_%a.out" --export=ALL,KGP="$KGP" "${BASH_SOURCE[0]}" "$plan" "$out" "$@")
  array=${array%%;*}
  echo "array job $array: $shards shards of $plan -> $out"
  if [ "${KGP_NO_REPORT:-0}" = 1 ] || ! "$KGP" report --help >/dev/null 2>&1; then
    echo "no report job (KGP_NO_REPORT=1 or this kgp has no report command)"
    exit 0
  fi
  # shellcheck disable=SC2086
  report=$(sbatch --parsable ${KGP_SBATCH_ARGS:-} --dependency=afterok:"$array" --job-name=kgp-report \
    --output="$out/logs/report-%j.out" --export=ALL,KGP="$KGP",KGP_STUDY_ROLE=report "${BASH_SOURCE[0]}" "$plan" "$out")
  echo "report job ${report%%;*}: after every shard succeeded -> $out/report.html"
  exit 0
fi

KGP=${KGP:-kgp}
if [ "${KGP_STUDY_ROLE:-shard}" = report ]; then
  exec "$KGP" report "$out" -o "$out/report.html"
fi
# --- one array task: its shard of the batch, with as many workers as CPUs it was given
exec "$KGP" batch "$plan" --out "$out" --shard slurm --jobs "${SLURM_CPUS_PER_TASK:-1}" "$@"
