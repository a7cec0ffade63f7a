#!/bin/bash
# A real single-node Slurm, started here, runs the examples/slurm job arrays (issue 15): a
# 4-joint design campaign of 16 restarts and a 4-joint map of 200 locations, each as an array of
# 4 shards (sbatch --wait --array=1-4) and a merge job that depends on it (afterok); the merged
# files must equal what one process writes (the time_s column aside, the only one that depends
# on timing).
#
#   run_slurm.sh BIN_DIR SOURCE_DIR
#
# It starts munged (as the munge user, its key, socket and logs in a temporary directory),
# slurmctld and slurmd (a generated slurm.conf: this host and its CPUs, unprivileged ports,
# proctrack/linuxproc, task/none, state and spool in the temporary directory) and stops them by
# pid at exit, whatever happens. Exit 77 (ctest: skipped) only where Slurm or munge are not
# installed or the test cannot run them (not root); any other failure is a failure.
set -uo pipefail
bin=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
skip() { echo "SKIPPED: $*" >&2; exit 77; }
fail() {
  echo "FAILED: $*" >&2
  for log in "$tmp"/*.log "$tmp"/out/*.log; do
    [ -f "$log" ] && { echo "---- $log" >&2; tail -n 30 "$log" >&2; }
  done
  exit 1
}
for exe in munged mungekey slurmctld slurmd sbatch scontrol; do
  command -v "$exe" > /dev/null ||
    skip "$exe not found: install Debian's slurm-wlm and munge (apt-get install slurm-wlm munge)"
done
[ "$(id -u)" = 0 ] || skip "the test starts munged as the munge user and slurmd as root: run it as root"
id munge > /dev/null 2>&1 || skip "no munge user (the munge package creates it)"

tmp=$(mktemp -d /tmp/ftk-slurm.XXXXXX)
pids=()
cleanup() {
  for ((i = ${#pids[@]} - 1; i >= 0; --i)); do kill "${pids[i]}" 2> /dev/null; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2> /dev/null
  done
  rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 1' INT TERM
chmod 755 "$tmp"
mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool" "$tmp/out"
chown munge: "$tmp/munge"
chmod 711 "$tmp/munge"

# munge: a key of our own and a socket in $tmp (not /run/munge, which a system munged may own).
mungekey --create --keyfile="$tmp/munge/munge.key" || fail "mungekey"
chown munge: "$tmp/munge/munge.key"
chmod 400 "$tmp/munge/munge.key"
runuser -u munge -- munged --foreground --force --key-file="$tmp/munge/munge.key" \
  --socket="$tmp/munge/munge.socket" --pid-file="$tmp/munge/munged.pid" \
  --log-file="$tmp/munge/munged.log" --seed-file="$tmp/munge/munged.seed" 2> "$tmp/munged.log" &
pids+=($!)
for _ in $(seq 50); do [ -S "$tmp/munge/munge.socket" ] && break; sleep 0.1; done
[ -S "$tmp/munge/munge.socket" ] || fail "munged did not start"

# Two free unprivileged ports.
read -r p1 p2 < <(python3 -c 'import socket
s=[socket.socket() for _ in range(2)]
[x.bind(("127.0.0.1",0)) for x in s]
print(*[x.getsockname()[1] for x in s])')
host=$(hostname -s)
cpus=$(nproc)
cat > "$tmp/slurm.conf" <<CONF
ClusterName=ftktest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$p1
SlurmdPort=$p2
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/munge.socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
MailProg=/bin/true
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=ftk Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$tmp/slurm.conf
slurmctld -D -i -f "$SLURM_CONF" > "$tmp/slurmctld.out.log" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" > "$tmp/slurmd.out.log" 2>&1 &
pids+=($!)
up=0
for _ in $(seq 100); do
  state=$(scontrol show node "$host" 2> /dev/null | grep -o 'State=[A-Z+_]*')
  case $state in State=IDLE*) up=1; break ;; esac
  sleep 0.2
done
[ $up = 1 ] || fail "the node did not come up ($state)"
echo "slurm up: node $host, $cpus CPUs, ports $p1 $p2" >&2

export FTK_BIN=$bin FTK_WAIT=1
cd "$tmp/out"
design=(--dh "$src/data/baselines/4dof.csv" --restarts 16 --max-evaluations 200 --seed 7)
map=(--dh "$src/data/baselines/4dof.csv" --around 200 --radius 0.3 --ik-starts 8 --seed 3)

"$src/examples/slurm/submit.sh" 4 "$tmp/out/design" ftk_design "${design[@]}" ||
  fail "the design array or its merge failed"
"$src/examples/slurm/submit.sh" 4 "$tmp/out/map" ftk_map "${map[@]}" ||
  fail "the map array or its merge failed"

"$bin/ftk_design" "${design[@]}" --threads 2 --quiet --out single_design.csv || fail "single design"
"$bin/ftk_map" "${map[@]}" --threads 2 --quiet --out single_map.csv --summary single_summary.csv ||
  fail "single map"

# time_s aside: its column blanked in both.
blank_time() {
  awk -F, -v OFS=, '/^#/ { print; next }
    !h { h = 1; for (i = 1; i <= NF; ++i) if ($i == "time_s") t = i; print; next }
    { if (t) $t = ""; print }' "$1"
}
for k in 1 2 3 4; do
  [ -s "design.shard_$k.csv" ] || fail "no design.shard_$k.csv"
  [ -s "map.shard_$k.csv" ] || fail "no map.shard_$k.csv"
done
rows=$(grep -vc '^#' design.csv)
[ "$rows" -ge 2 ] || fail "design.csv has no rows"
cmp <(blank_time design.csv) <(blank_time single_design.csv) ||
  { diff <(blank_time design.csv) <(blank_time single_design.csv) | head >&2; fail "merged design.csv differs from one process's"; }
cmp map.csv single_map.csv || { diff map.csv single_map.csv | head >&2; fail "merged map.csv differs"; }
[ "$(grep -vc '^#' map.csv)" = 201 ] || fail "map.csv does not have 200 rows"
cmp map.summary.csv single_summary.csv ||
  { diff map.summary.csv single_summary.csv >&2; fail "the merged summary differs"; }
echo "ok: 4 shards of 16 restarts and of 200 locations on Slurm, merged = one process" >&2
