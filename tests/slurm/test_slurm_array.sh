#!/usr/bin/env bash
# A real Slurm on this machine: a single-node cluster (munged, slurmctld,
# slurmd) of its own in a temporary directory, the smoke grid submitted with
# scripts/slurm/submit.sh as a 4-task job array plus its merge job, and the
# merged file compared with an unsharded run's (content digest, swerve inspect).
# Every daemon it starts is stopped on exit, whatever happens.
#
#   tests/slurm/test_slurm_array.sh path/to/swerve
#
# Needs root (slurmd runs the jobs) and Debian's slurmctld slurmd slurm-client
# munge (scripts/install-slurm.sh); it installs nothing. Without them it exits
# 77 (ctest: skipped), or fails when SWERVE_SLURM_REQUIRED=1 (CI).
set -euo pipefail
if [ "$#" -ne 1 ]; then
  echo "usage: $0 path/to/swerve" >&2
  exit 2
fi
swerve=$(realpath "$1")
src=$(cd "$(dirname "$0")/../.." && pwd)
skip() {
  echo "slurm test skipped: $*"
  if [ "${SWERVE_SLURM_REQUIRED:-0}" = 1 ]; then exit 1; fi
  exit 77
}
for tool in munged slurmctld slurmd sbatch squeue scontrol sinfo; do
  PATH=$PATH:/usr/sbin command -v "$tool" >/dev/null || skip "$tool is not installed (scripts/install-slurm.sh)"
done
[ "$(id -u)" -eq 0 ] || skip "needs root"
export PATH=$PATH:/usr/sbin
t0=$(date +%s.%N)

work=$(mktemp -d /tmp/swerve-slurm.XXXXXX)
chmod 755 "$work"
single_pid=
cleanup() {
  local rc=$?
  if [ -n "${single_pid:-}" ]; then
    kill "$single_pid" 2>/dev/null || true
    wait "$single_pid" 2>/dev/null || true
  fi
  # Jobs first (a failure can leave tasks running): cancelled through our own
  # slurmctld (SLURM_CONF), waited for, so no slurmstepd or swerve outlives us.
  if [ -s "$work/slurmctld.pid" ] && kill -0 "$(cat "$work/slurmctld.pid")" 2>/dev/null; then
    scancel --quiet --full --user=root 2>/dev/null || true
    for _ in $(seq 100); do
      [ -z "$(squeue -h -t PD,CF,R,CG,S 2>/dev/null)" ] && break
      sleep 0.2
    done
  fi
  # Then our daemons, by the pids they wrote.
  for f in "$work"/slurmd.pid "$work"/slurmctld.pid "$work"/munge/munged.pid; do
    if [ -s "$f" ]; then kill "$(cat "$f")" 2>/dev/null || true; fi
  done
  for f in "$work"/slurmd.pid "$work"/slurmctld.pid "$work"/munge/munged.pid; do
    [ -s "$f" ] || continue
    p=$(cat "$f")
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null || true
  done
  if [ "$rc" -ne 0 ]; then
    for log in "$work"/slurmctld.log "$work"/slurmd.log "$work"/out/slurm-*.out; do
      [ -f "$log" ] && { echo "---- $log (last lines)"; tail -n 20 "$log"; }
    done
  fi
  rm -rf "$work"
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

fail() {
  echo "slurm test FAILED: $*" >&2
  exit 1
}

# Two free TCP ports on the loopback for slurmctld and slurmd.
read -r ctld_port slurmd_port < <(python3 -c '
import socket
socks = [socket.socket() for _ in range(2)]
for s in socks: s.bind(("127.0.0.1", 0))
print(*[s.getsockname()[1] for s in socks])')

# munge with a key and socket of its own (not /run/munge: a system munged may be there).
mkdir -m 700 "$work/munge"
head -c 1024 /dev/urandom >"$work/munge/munge.key"
chmod 600 "$work/munge/munge.key"
munged --force --socket="$work/munge/munge.sock" --key-file="$work/munge/munge.key" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" --seed-file="$work/munge/munged.seed"

host=$(hostname -s)
cpus=$(nproc)
mem_mb=$(slurmd -C | sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p')
mkdir -p "$work/state" "$work/spool" "$work/out"
cat >"$work/slurm.conf" <<EOF
ClusterName=swervetest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/munge.sock
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MailProg=/bin/true
SchedulerParameters=batch_sched_delay=0
ReturnToService=2
NodeName=swerve0 NodeHostname=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=test Nodes=swerve0 Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$work/slurm.conf
unset SLURM_ARRAY_TASK_ID SLURM_ARRAY_TASK_COUNT SLURM_ARRAY_TASK_MIN SLURM_JOB_ID
slurmctld -f "$SLURM_CONF" -c -i
slurmd -f "$SLURM_CONF" -N swerve0
for _ in $(seq 100); do
  state=$(sinfo -h -n swerve0 -o %T 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "$state" = idle ] || fail "node swerve0 is '$state', not idle, after 20 s"
t_up=$(date +%s.%N)

# The sharded run on the cluster: 4 tasks of 1 CPU each (2 at a time on 2 cores).
submitted=$(SWERVE="$swerve" "$src/scripts/slurm/submit.sh" "$src/grids/smoke.toml" 4 "$work/out" \
  --cpus-per-task=1 --mem-per-cpu=512M --time=10) || fail "scripts/slurm/submit.sh failed"
echo "$submitted"
array=$(sed -n 's/^array job \([0-9]*\):.*/\1/p' <<<"$submitted")
merge=$(sed -n 's/^merge job \([0-9]*\):.*/\1/p' <<<"$submitted")
[ -n "$array" ] && [ -n "$merge" ] || fail "submit.sh printed no job ids"

# The unsharded run meanwhile, on the same cores.
# In the background, so that a signal to this script is handled at once.
"$swerve" generate "$src/grids/smoke.toml" -o "$work/single.h5" --quiet >"$work/single.out" &
single_pid=$!
wait "$single_pid" || fail "the unsharded run failed"
single_pid=

for _ in $(seq 600); do
  [ -z "$(squeue -h -j "$array,$merge" -t PD,CF,R,CG,S 2>/dev/null)" ] && break
  sleep 0.5
done
[ -z "$(squeue -h -j "$array,$merge" -t PD,CF,R,CG,S)" ] || fail "jobs still queued or running after 300 s"
t_done=$(date +%s.%N)

# Exit codes without accounting: every task and the merge COMPLETED, 0:0.
jobs=$(scontrol -o show job "$array"; scontrol -o show job "$merge")
tasks=$(grep -c "ArrayJobId=$array " <<<"$jobs" || true)
[ "$tasks" -eq 4 ] || fail "expected 4 array tasks, scontrol shows $tasks"
bad=$(grep -v 'JobState=COMPLETED .*ExitCode=0:0' <<<"$jobs" || true)
[ -z "$bad" ] || fail "a job did not complete: $bad"

for k in 0 1 2 3; do
  part=$(printf '%s/out/part-%05d.h5' "$work" "$k")
  [ -f "$part" ] || fail "$part is missing"
  h5dump -a /shard "$part" | grep -q "\"$k/4\"" || fail "$part is not shard $k/4"
done
digest() { "$swerve" inspect "$1" | sed -n 's/^digest *\([0-9a-f]*\) .*/\1/p'; }
single=$(digest "$work/single.h5")
merged=$(digest "$work/out/data.h5")
[ -n "$single" ] || fail "no digest for the unsharded run"
[ "$single" = "$merged" ] || fail "the merged shards (digest $merged) differ from the unsharded run ($single)"
cases=$("$swerve" inspect "$work/out/data.h5" | sed -n 's/^grid *[^:]*: \([0-9]*\) cases.*/\1/p')
printf 'slurm test passed: %s cases, 4-task array + merge: content digest %s equals the unsharded run'"'"'s; ' \
  "$cases" "$merged"
awk -v a="$t0" -v b="$t_up" -v c="$t_done" -v d="$(date +%s.%N)" \
  'BEGIN { printf "cluster up in %.1f s, submitted to merged in %.1f s, %.1f s in all\n", b - a, c - b, d - a }'
