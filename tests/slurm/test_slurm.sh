#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# tools/slurm/ on a real one-node Slurm cluster: starts munged, slurmctld and slurmd on
# localhost with a private configuration in a temporary directory, submits a 4-task array of a
# small sweep plus the dependent merge (tools/slurm/submit.sh), waits (bounded), and compares
# the merged result byte for byte with a local --jobs 2 run (all but the record of how each was
# made: metrics.json "invocation", report.txt's header). Stops every daemon it started.
#   tests/slurm/test_slurm.sh ARMBENCH_EXE SOURCE_DIR
# Exit 77 (ctest SKIP_RETURN_CODE) only when not root or a Slurm/MUNGE binary is missing.
set -euo pipefail
exe=$1
src=$2
skip() {
  echo "SKIP: $*"
  exit 77
}
[ "$(id -u)" -eq 0 ] || skip "needs root to start slurmctld, slurmd and munged"
for b in munged mungekey slurmctld slurmd sbatch squeue scontrol sinfo python3; do
  command -v "$b" >/dev/null || skip "$b not found (Debian packages slurm-wlm and munge)"
done

tmp=$(mktemp -d /tmp/armbench-slurm-XXXXXX)
chmod 711 "$tmp"  # munged wants its socket's directory searchable
pids=()
cleanup() {
  local status=$?
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null || true
  done
  if [ "$status" -ne 0 ] && [ "$status" -ne 77 ]; then
    for f in "$tmp"/*.log "$tmp"/jobs/*.log; do
      [ -f "$f" ] && { echo "== $f"; tail -n 20 "$f"; }
    done
  fi
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# Two free TCP ports for slurmctld and slurmd.
free_port() {
  local p
  for _ in $(seq 100); do
    p=$((20000 + RANDOM % 30000))
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; then
      echo "$p"
      return
    fi
  done
  fail "no free port"
}
ctld_port=$(free_port)
slurmd_port=$(free_port)
[ "$ctld_port" != "$slurmd_port" ] || slurmd_port=$((ctld_port + 1))

# MUNGE with its own key and socket.
mungekey --create --keyfile="$tmp/munge.key" --bits=1024 >/dev/null 2>&1 ||
  dd if=/dev/urandom of="$tmp/munge.key" bs=128 count=1 status=none
chmod 600 "$tmp/munge.key"
munged --foreground --force --socket="$tmp/munge.socket" --key-file="$tmp/munge.key" \
  --pid-file="$tmp/munged.pid" --log-file="$tmp/munged.log" --seed-file="$tmp/munge.seed" \
  >"$tmp/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$tmp/munge.socket" ] && break; sleep 0.1; done
[ -S "$tmp/munge.socket" ] || fail "munged did not start"

# Slurm's daemons find each other by the name localhost: without it (a chroot with no
# /etc/hosts) slurmd retries for ever, so say so at once.
getent hosts localhost >/dev/null || fail "the name localhost does not resolve (no /etc/hosts?)"

cpus=$(nproc)
mem_mb=$(($(awk '/^MemTotal:/ {print $2}' /proc/meminfo) / 1024 - 1024))
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/jobs"
cat >"$tmp/slurm.conf" <<EOF
ClusterName=armbenchtest
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge.socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
SchedulerParameters=sched_interval=1
MpiDefault=none
SwitchType=switch/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
ReturnToService=2
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=armbench Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$tmp/slurm.conf
slurmctld -D -i -f "$SLURM_CONF" >"$tmp/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -N localhost -f "$SLURM_CONF" >"$tmp/slurmd.out" 2>&1 &
slurmd_pid=$!
pids+=($slurmd_pid)
for _ in $(seq 150); do
  # A daemon that stopped at start (e.g. slurmd without /sys/fs/cgroup in a chroot) fails the
  # test at once with its own reason, instead of a node polled until ctest's timeout.
  kill -0 "$slurmd_pid" 2>/dev/null ||
    fail "slurmd exited at start: $(grep -m1 error "$tmp/slurmd.out" || tail -n 1 "$tmp/slurmd.out")"
  state=$(sinfo -h -n localhost -o %t 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "$state" = idle ] || fail "the node did not come up (state '$state')"

# Case 1, the sweep: the observer study's noise sweep, 2 x 2 combinations x 2 seeds (8
# members), short. Case 2: a plain sweep of three gains whose second (member 1, in shard 2/2)
# diverges at once: its task exits 3 (complete, a member failed), the merge still runs
# (afterany) and writes the result with the failure listed, exit 3.
axes='[{"name":"noise_std","paths":["sensors.position.noise_std"],"values":[0,0.001]},'
axes+='{"name":"mismatch","paths":["observers.*.nominal.mass_scale"],"values":[1,1.2]}]'
run_options=(--seeds 2 --set duration=0.6 --set "sweep.axes=$axes")
scenario=$src/scenarios/er3_noise_study.json
gains='{"axes":[{"name":"kp","paths":["controller.kp","controller.kd"],'
gains+='"values":[[800,40],[1e9,1e7],[400,20]],"labels":["a","b","c"]}]}'
failing_options=(--set duration=0.3 --set metrics.from=0 --set report=none
  --set plant.torque_limit=ignore --set "sweep=$gains")
failing=$src/scenarios/er3_table2.json
cd "$tmp/jobs"
read -r array merge < <(ARMBENCH=$exe SBATCH_ARGS="--time=5" \
  bash "$src/tools/slurm/submit.sh" 4 "$scenario" "$tmp/jobs/shards" "$tmp/jobs/merged" \
  "${run_options[@]}")
read -r farray fmerge < <(ARMBENCH=$exe SBATCH_ARGS="--time=5" \
  bash "$src/tools/slurm/submit.sh" 2 "$failing" "$tmp/jobs/fshards" "$tmp/jobs/fmerged" \
  "${failing_options[@]}")
echo "submitted array $array, merge $merge; with a failing member: array $farray, merge $fmerge"
"$exe" run "$scenario" "${run_options[@]}" --jobs 2 --quiet --out "$tmp/local" >/dev/null
status=0
"$exe" run "$failing" "${failing_options[@]}" --jobs 2 --quiet --out "$tmp/flocal" >/dev/null ||
  status=$?
[ "$status" -eq 3 ] || fail "the local run with a diverging member exited $status, not 3"

deadline=$((SECONDS + 140))
while [ -n "$(squeue -h -j "$array,$merge,$farray,$fmerge" 2>/dev/null)" ]; do
  [ "$SECONDS" -lt "$deadline" ] || fail "the jobs did not finish within 140 s: $(squeue)"
  sleep 0.5
done
# "STATE EXIT" of each job (each task of an array), e.g. "COMPLETED 0:0 FAILED 3:0".
job_states() {
  scontrol -o show job "$1" | sed -n 's/.*JobState=\([A-Z_]*\).* ExitCode=\([0-9:]*\).*/\1 \2/p' |
    tr '\n' ' '
}
for job in "$array" "$merge"; do
  states=$(job_states "$job" | tr ' ' '\n' | grep -v : | sort -u | tr '\n' ' ')
  [ "$states" = "COMPLETED " ] || fail "job $job: $(job_states "$job")"
done
for k in 1 2 3 4; do
  [ -f "$tmp/jobs/shards/shard-$k/shard.json" ] || fail "array task $k wrote no shard"
done
# The failing sweep: task 1 succeeded, task 2 (member 1) exited 3, the merge ran and exited 3.
tasks=$(for k in 1 2; do job_states "${farray}_$k"; done)
[ "$tasks" = "COMPLETED 0:0 FAILED 3:0 " ] || fail "tasks of $farray: '$tasks'"
[ "$(job_states "$fmerge")" = "FAILED 3:0 " ] || fail "merge $fmerge: $(job_states "$fmerge")"
grep -q "shard 2/2 complete; some members failed" "$tmp/jobs/fshards/shard-2.log" ||
  fail "task 2's log does not say its shard is complete"
grep -q "armbench: merge: FAILED member 1 (run kp=b): " "$tmp/jobs/fshards/merge.log" ||
  fail "the merge's log does not list the failed member"
[ -f "$tmp/jobs/fmerged/kp=b/FAILED.txt" ] || fail "the merged result does not hold kp=b/FAILED.txt"

# Byte for byte, all but the record of how each result was made (tests/same_result.py).
same_result() { python3 "$src/tests/same_result.py" "$1" "$2"; }
same_result "$tmp/local" "$tmp/jobs/merged"
same_result "$tmp/flocal" "$tmp/jobs/fmerged"
grep -q '"merged_from"' "$tmp/jobs/merged/metrics.json" || fail "merged metrics.json has no merged_from"
echo "PASS"
