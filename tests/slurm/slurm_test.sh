#!/usr/bin/env bash
# A study through a real Slurm: starts munged, slurmctld and slurmd on this machine (as root,
# without systemd: proctrack/linuxproc, task/none, everything in a temporary folder), submits a
# small plan with scripts/slurm/study.sbatch as a 2-shard job array, waits for it, checks that
# the batch folder equals a local `kgp batch` of the same plan byte for byte, and stops every
# daemon it started. Needs the Debian packages slurm-wlm and munge. Slow (about a minute).
# usage: slurm_test.sh SOURCE_DIR KGP
set -u
src=$(cd "$1" && pwd)
kgp=$(cd "$(dirname "$2")" && pwd)/$(basename "$2")
fail() { echo "FAILED: $*"; exit 1; }

[ "$(id -u)" = 0 ] || fail "must run as root (slurmd runs jobs as their user)"
for c in munged slurmctld slurmd sbatch squeue scontrol; do
  command -v "$c" >/dev/null || fail "$c not found: apt-get install -y slurm-wlm munge"
done

tmp=$(mktemp -d /tmp/kgp-slurm.XXXXXX)
chmod 700 "$tmp"
started=()  # pid files of the daemons this test started
cleanup() {
  for pidfile in "${started[@]}"; do
    [ -s "$pidfile" ] || continue
    pid=$(cat "$pidfile")
    kill "$pid" 2>/dev/null
    for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null
  done
  rm -rf "$tmp"
}
trap cleanup EXIT

# --- munge, with its own key and socket
mkdir -p "$tmp/munge"
chmod 700 "$tmp/munge"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
socket=$tmp/munge/munge.socket
started+=("$tmp/munge/munged.pid")
munged --force --socket="$socket" --key-file="$tmp/munge/munge.key" --pid-file="$tmp/munge/munged.pid" \
  --log-file="$tmp/munge/munged.log" --seed-file="$tmp/munge/munged.seed" ||
  fail "munged did not start: $(cat "$tmp/munge/munged.log" 2>/dev/null)"

# --- a one-node cluster on free ports
free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
host=$(hostname -s)
mkdir -p "$tmp/state" "$tmp/spool"
cat >"$tmp/slurm.conf" <<CONF
ClusterName=kgptest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=kgp Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$tmp/slurm.conf
started+=("$tmp/slurmctld.pid" "$tmp/slurmd.pid")
slurmctld -c || fail "slurmctld did not start: $(cat "$tmp/slurmctld.log" 2>/dev/null)"
slurmd || fail "slurmd did not start: $(cat "$tmp/slurmd.log" 2>/dev/null)"
for _ in $(seq 1 150); do
  sinfo -h -o %t 2>/dev/null | grep -qE '^(idle|mix|alloc)' && break
  sleep 0.2
done
sinfo -h -o %t 2>/dev/null | grep -qE '^idle' ||
  fail "the node did not come up: $(sinfo 2>&1); $(tail -5 "$tmp/slurmctld.log")"

# --- the study: 1 task x 2 methods x 2 seeds, in 2 shards
cat >"$tmp/plan.json" <<JSON
{"kgp": "study/1", "name": "slurm-test", "tasks": ["obstacle"], "methods": ["tree", "linear"], "seeds": 2,
 "experiment_folder": "$src/assets/experiments",
 "settings": ["evolution.population=20", "evolution.generations=4", "evolution.snapshot_every=2"]}
JSON
# kgp with a stand-in `report` command, so the afterok report job is exercised whether or not
# this kgp has its own report yet.
cat >"$tmp/kgp-with-report" <<SH
#!/usr/bin/env bash
if [ "\$1" = report ]; then
  [ "\$2" = --help ] && exit 0
  "$kgp" batch --status "\$2" >"\$4"
  exit
fi
exec "$kgp" "\$@"
SH
chmod +x "$tmp/kgp-with-report"
cd "$tmp" || exit 1
submitted=$(KGP=$tmp/kgp-with-report bash "$src/scripts/slurm/study.sbatch" "$tmp/plan.json" "$tmp/cluster" 2) ||
  fail "submitting failed: $submitted"
job=$(sed -n 's/^array job \([0-9]*\):.*/\1/p' <<<"$submitted")
report=$(sed -n 's/^report job \([0-9]*\):.*/\1/p' <<<"$submitted")
[ -n "$job" ] && [ -n "$report" ] || fail "no array and report job ids in: $submitted"
for _ in $(seq 1 600); do
  [ -z "$(squeue -h -j "$job,$report" 2>/dev/null)" ] && break
  sleep 0.5
done
[ -z "$(squeue -h -j "$job,$report" 2>/dev/null)" ] || fail "jobs $job, $report still queued after 300 s"
echo "array job $job and report job $report finished"

"$kgp" batch "$tmp/plan.json" --quiet --out "$tmp/local" >/dev/null || fail "local kgp batch failed"
status=$("$kgp" batch --status "$tmp/cluster")
passed=0
failed=0
check() {  # check NAME CONDITION-EXIT-CODE
  if [ "$2" = 0 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAILED: $1"; fi
}
check "both shards logged" $([ "$(ls "$tmp/cluster/logs" | grep -c '^shard-')" = 2 ] && echo 0 || echo 1)
check "every run finished on the cluster ($status)" $(grep -q "^missing: none$" <<<"$status" && echo 0 || echo 1)
check "the report job ran after every shard" $(grep -q "^missing: none$" "$tmp/cluster/report.html" 2>/dev/null && echo 0 || echo 1)
check "the cluster's batch folder equals a local batch byte for byte" \
  $(diff -r -x logs -x report.html "$tmp/local" "$tmp/cluster" >/dev/null && echo 0 || echo 1)
[ "$failed" = 0 ] || cat "$tmp"/cluster/logs/* "$tmp/slurmd.log" 2>/dev/null | tail -40
echo "$passed passed, $failed failed"
[ "$failed" = 0 ]
