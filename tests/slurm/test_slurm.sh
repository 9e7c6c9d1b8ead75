#!/usr/bin/env bash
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
pids+=($!)
for _ in $(seq 150); do
  state=$(sinfo -h -n localhost -o %t 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "$state" = idle ] || fail "the node did not come up (state '$state')"

# The sweep: the observer study's noise sweep, 2 x 2 combinations x 2 seeds (8 members), short.
axes='[{"name":"noise_std","paths":["sensors.position.noise_std"],"values":[0,0.001]},'
axes+='{"name":"mismatch","paths":["observers.*.nominal.mass_scale"],"values":[1,1.2]}]'
run_options=(--seeds 2 --set duration=0.6 --set "sweep.axes=$axes")
scenario=$src/scenarios/er3_noise_study.json
cd "$tmp/jobs"
read -r array merge < <(ARMBENCH=$exe SBATCH_ARGS="--time=5" \
  bash "$src/tools/slurm/submit.sh" 4 "$scenario" "$tmp/jobs/shards" "$tmp/jobs/merged" \
  "${run_options[@]}")
echo "submitted array $array, merge $merge"
"$exe" run "$scenario" "${run_options[@]}" --jobs 2 --quiet --out "$tmp/local" >/dev/null

deadline=$((SECONDS + 120))
while [ -n "$(squeue -h -j "$array,$merge" 2>/dev/null)" ]; do
  [ "$SECONDS" -lt "$deadline" ] || fail "the jobs did not finish within 120 s: $(squeue)"
  sleep 0.5
done
for job in "$array" "$merge"; do
  states=$(scontrol -o show job "$job" | grep -o 'JobState=[A-Z_]*' | sort -u | tr '\n' ' ')
  [ "$states" = "JobState=COMPLETED " ] || fail "job $job: $states"
done
for k in 1 2 3 4; do
  [ -f "$tmp/jobs/shards/shard-$k/shard.json" ] || fail "array task $k wrote no shard"
done

# Byte for byte, all but the record of how each result was made.
python3 - "$tmp/local" "$tmp/jobs/merged" <<'PY'
import os, sys

def files(root):
    out = {}
    for d, _, names in os.walk(root):
        for n in names:
            if n == ".armbench-result":  # the commit marker: pid and time of the commit
                continue
            p = os.path.join(d, n)
            text = open(p, "rb").read().decode("utf-8", "replace")
            if n == "report.txt" and text.startswith("command:"):
                text = text[text.index("\n\n") + 2:]
            if n == "metrics.json":  # drop the "invocation" object (dump(2))
                lines, keep, skipping = text.split("\n"), [], False
                for line in lines:
                    if line.startswith('  "invocation": {'):
                        skipping = True
                    elif skipping and line.startswith("  }"):
                        skipping = False
                    elif not skipping:
                        keep.append(line)
                text = "\n".join(keep)
            out[os.path.relpath(p, root)] = text
    return out

a, b = files(sys.argv[1]), files(sys.argv[2])
if sorted(a) != sorted(b):
    sys.exit("FAIL: different files: %s" % sorted(set(a) ^ set(b)))
bad = [n for n in a if a[n] != b[n]]
if bad:
    sys.exit("FAIL: files differ: %s" % bad)
print("merged result of %d files identical to the local --jobs 2 run" % len(a))
PY
grep -q '"merged_from"' "$tmp/jobs/merged/metrics.json" || fail "merged metrics.json has no merged_from"
echo "PASS"
