#!/usr/bin/env bash
# The campaign's Slurm launcher against a real one-node Slurm: the test starts munged, slurmctld
# and slurmd (Debian's slurm-wlm and munge; bash ci/setup.sh slurm) in a temporary folder on
# private ports, runs `wingbeat campaign` with [Launcher] type=slurm on the tiny bee (one state,
# its precursor, 2 realizations and the laminar run: a precursor array, a run array that waits
# for it, a statistics job that waits for both), waits for the queue to empty, and checks that
# every task finished under Slurm and the statistics were written. Submitted again, the campaign
# sends no finished task. Skips (exit 77), saying why, where Slurm is not installed or its
# daemons cannot start here.
# Usage: campaign_slurm_test.sh WINGBEAT MPIEXEC
set -euo pipefail
exe=$1 mpiexec=$2
here=$(cd "$(dirname "$0")" && pwd)
skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*" >&2; exit 1; }
for p in munged slurmctld slurmd sbatch squeue sinfo scontrol; do
  command -v "$p" > /dev/null || skip "$p is not installed (bash ci/setup.sh slurm)"
done
[ "$(id -u)" -eq 0 ] || skip "the one-node cluster runs its daemons as root (slurmd), and this is not root"

work=$(mktemp -d)
export SLURM_CONF=$work/slurm.conf
stop_cluster() {
  scontrol shutdown > /dev/null 2>&1 || true
  for f in slurmctld.pid slurmd.pid munged.pid; do
    [ -f "$work/$f" ] && kill "$(cat "$work/$f")" 2> /dev/null || true
  done
  sleep 0.5
  [ -n "${KEEP:-}" ] || rm -rf "$work"
}
trap stop_cluster EXIT
host=$(hostname -s)
port=$((20000 + RANDOM % 20000))
# The node's CPUs: the machine's (nproc alone honours OMP_NUM_THREADS=1), at least the 2 that a
# 2-rank run asks for (config_overrides lets slurmd take the configured count).
cpus=$(nproc --all)
[ "$cpus" -ge 2 ] || cpus=2
mkdir -p "$work/state" "$work/spool" "$work/log"
dd if=/dev/urandom of="$work/munge.key" bs=1024 count=1 2> /dev/null
chmod 400 "$work/munge.key"
munged --key-file="$work/munge.key" --socket="$work/munge.sock" --pid-file="$work/munged.pid" \
  --log-file="$work/log/munged.log" --seed-file="$work/munge.seed" --force ||
  skip "munged does not start here: $(tail -n 3 "$work/log/munged.log" 2> /dev/null)"
cat > "$SLURM_CONF" <<CONF
ClusterName=wingbeat-test
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge.sock
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SlurmdParameters=config_overrides
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -c || skip "slurmctld does not start here: $(tail -n 3 "$work/log/slurmctld.log" 2> /dev/null)"
slurmd || skip "slurmd does not start here: $(tail -n 3 "$work/log/slurmd.log" 2> /dev/null)"
for _ in $(seq 1 100); do
  sinfo -h -o %t 2> /dev/null | grep -q idle && break
  sleep 0.2
done
sinfo -h -o %t 2> /dev/null | grep -q idle ||
  skip "the one-node cluster did not come up: $(sinfo 2>&1 | tail -n 2); $(tail -n 3 "$work/log/slurmd.log")"
echo "slurm: one-node cluster up ($host, $cpus CPUs, port $port)"

cat > "$work/slurm.ini" <<INI
[Campaign]
base=$here/campaign/tiny_bee.ini;
folder=c;
realizations=2;
beats=2;
ranks_per_run=2;
stats_beats=2 2;
[Precursor]
n=16;
[Launcher]
type=slurm;
mpirun=$mpiexec -np {ranks} --oversubscribe;
time_limit=10;
[State A_I033]
series=A;
intensity=0.33;
integral_scale=0.77;
INI
"$exe" campaign "$work/slurm.ini" > "$work/submit.log" 2>&1 || { cat "$work/submit.log"; fail "the submission failed"; }
grep -q 'slurm: submitted precursors [0-9]*, runs [0-9]*, statistics [0-9]*' "$work/submit.log" ||
  { cat "$work/submit.log"; fail "no job ids"; }
echo "$(grep 'slurm: submitted' "$work/submit.log")"
for _ in $(seq 1 600); do
  [ -z "$(squeue -h 2> /dev/null)" ] && break
  # A job this cluster can never run (more CPUs than it has) would wait forever: fail at once.
  if squeue -h -o %r 2> /dev/null | grep -q 'PartitionConfig\|ReqNodeNotAvail'; then squeue; fail "a job cannot run on this cluster"; fi
  sleep 0.5
done
[ -z "$(squeue -h)" ] || { squeue; fail "the jobs did not finish in 300 s"; }
for t in laminar A_I033/precursor A_I033/r01 A_I033/r02; do
  [ -f "$work/c/$t/campaign_done.txt" ] || { cat "$work"/c/slurm/logs/* 2> /dev/null | tail -n 30; fail "task $t did not finish"; }
done
[ "$(grep -c '^A_I033,r0[12],2' "$work/c/stats/beats.csv")" -eq 2 ] || { cat "$work"/c/slurm/logs/*stats*; fail "statistics missing"; }
n_logs=$(ls "$work/c/slurm/logs" | wc -l)
[ "$n_logs" -eq 5 ] || { ls "$work/c/slurm/logs"; fail "$n_logs job logs, want 5 (1 precursor, 3 runs, statistics)"; }
grep -q 'task A_I033/r02: done' "$work"/c/slurm/logs/*runs* || fail "the run array's logs do not show the realizations"
echo "slurm: 4 tasks finished as 4 array tasks and a statistics job; beats.csv holds both realizations"
"$exe" campaign "$work/slurm.ini" > "$work/again.log" 2>&1 || { cat "$work/again.log"; fail "the second submission failed"; }
grep -q 'slurm: 0 precursor task(s), 0 run task(s) to submit' "$work/again.log" || { cat "$work/again.log"; fail "finished tasks were submitted again"; }
grep -q 'slurm: submitted precursors -, runs -, statistics [0-9]*' "$work/again.log" || fail "no statistics job the second time"
for _ in $(seq 1 120); do  # let it end before the daemons stop
  [ -z "$(squeue -h 2> /dev/null)" ] && break
  sleep 0.5
done
echo "slurm: submitted again, only the statistics job went out"
echo "campaign slurm test passed"
