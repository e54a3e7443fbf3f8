#!/usr/bin/env bash
# quern sweep on a real single-node Slurm cluster (Debian slurm-wlm and munge on localhost),
# configured and started here: the job array's sweep.csv must be byte-identical to the local
# run's. Fails (never skips) when Slurm cannot be started.
# Usage: slurm_sweep_test.sh QUERN_BINARY REPO_ROOT
set -euo pipefail
quern=$1
repo=$2
study="$repo/studies/goat_rda_offset_sweep.yaml"
work=$(mktemp -d /tmp/quern_slurm_XXXXXX)
started=()
cleanup() {
  local status=$?
  for pid in "${started[@]:-}"; do [ -n "$pid" ] && kill "$pid" 2>/dev/null || true; done
  # slurmctld saves its state into $work as it stops: wait for the daemons (10 s at most, then
  # SIGKILL) before removing the folder, and keep the test's own verdict whatever the removal does.
  for pid in "${started[@]:-}"; do
    [ -n "$pid" ] || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
    kill -9 "$pid" 2>/dev/null || true
  done
  rm -rf "$work" 2>/dev/null || { sleep 1; rm -rf "$work"; } || echo "slurm_sweep_test: could not remove $work" >&2
  exit "$status"
}
trap cleanup EXIT
fail() { echo "slurm_sweep_test: $*" >&2; exit 1; }

for tool in munged slurmctld slurmd sbatch sinfo; do
  command -v "$tool" >/dev/null || fail "$tool not found: install slurm-wlm and munge (.ci/deps)"
done

# munge: one daemon for the machine (it refuses to run as root without --force).
if ! munge -n >/dev/null 2>&1; then
  mkdir -p /run/munge /var/log/munge /var/lib/munge
  chown -R munge:munge /run/munge /var/log/munge /var/lib/munge /etc/munge 2>/dev/null || true
  [ -f /etc/munge/munge.key ] || /usr/sbin/mungekey --create --force >/dev/null 2>&1 || dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 2>/dev/null
  chown munge:munge /etc/munge/munge.key; chmod 400 /etc/munge/munge.key
  su -s /bin/sh munge -c /usr/sbin/munged || fail "cannot start munged"
  for _ in $(seq 20); do munge -n >/dev/null 2>&1 && break; sleep 0.5; done
fi
munge -n | unmunge >/dev/null || fail "munge does not work"

# A private cluster: its own config, state, logs and ports.
host=$(hostname)
mkdir -p "$work/state" "$work/spool"
export SLURM_CONF="$work/slurm.conf"
cat > "$SLURM_CONF" <<CONF
ClusterName=quern-test
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
SlurmctldPort=16817
SlurmdPort=16818
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -D -f "$SLURM_CONF" >"$work/slurmctld.out" 2>&1 & started+=($!)
sleep 2
slurmd -D -f "$SLURM_CONF" >"$work/slurmd.out" 2>&1 & started+=($!)
for _ in $(seq 60); do
  sinfo -h -o %T 2>/dev/null | grep -qx idle && break
  sleep 1
done
sinfo -h -o %T | grep -qx idle || { cat "$work/slurmctld.log" "$work/slurmd.log" >&2 || true; fail "the Slurm node did not come up"; }

"$quern" sweep "$study" --out "$work/local" >"$work/local.log" 2>&1 || { cat "$work/local.log" >&2; fail "local sweep failed"; }
"$quern" sweep "$study" --slurm --wait --out "$work/slurm" >"$work/slurm.log" 2>&1 || { cat "$work/slurm.log" >&2; fail "Slurm sweep failed"; }
grep -q "Submitted job array" "$work/slurm.log" || fail "no job array was submitted"
n=$(ls "$work/slurm/cases" | grep -c '^slurm-.*\.out$' || true)
[ "$n" -eq 9 ] || fail "expected 9 array task logs, found $n"
cmp "$work/local/sweep.csv" "$work/slurm/sweep.csv" || fail "sweep.csv differs between the local run and the Slurm array"
rows=$(($(wc -l < "$work/slurm/sweep.csv") - 1))
[ "$rows" -eq $((9 * 2 * 4)) ] || fail "sweep.csv has $rows rows, expected 9 cases x 2 phases x 4 regions"
# Collecting again from the folder gives the same table.
cp "$work/slurm/sweep.csv" "$work/first.csv"
"$quern" sweep --collect "$work/slurm" >/dev/null
cmp "$work/first.csv" "$work/slurm/sweep.csv" || fail "--collect does not reproduce sweep.csv"
echo "slurm_sweep_test: 9 array tasks on $(sinfo -h -o %N), sweep.csv identical to the local run"
