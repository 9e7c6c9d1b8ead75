#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Measures a command on a fresh Debian 12 machine: a clean clone of one branch, in a scratch
# copy of a pristine chroot (debootstrap --variant=minbase bookworm), run there as root.
#   tools/fresh_machine.sh REPO BRANCH COMMAND...
#     e.g. tools/fresh_machine.sh /work/main main bash tools/test.sh
# Environment: ARMBENCH_FRESH_ROOT (pristine root, default /work/fresh/root; never modified),
# ARMBENCH_FRESH_SCRATCH (where the copy goes, default /work/fresh/scratch.<pid>; removed at the
# end unless ARMBENCH_FRESH_KEEP=1), ARMBENCH_FRESH_LOG (the command's output, default
# <scratch>.log). Needs root (chroot, mount) and network for apt (deb.debian.org).
# Prints the wall time, the CPU time (user + sys of the command and its children, less
# sensitive to other load on the machine than the wall time) and the load average before and
# after: on a shared machine a wall time means little without the load it was measured under.
set -euo pipefail
if (($# < 3)); then
  sed -n '3,13p' "$0" >&2
  exit 2
fi
repo=$1 branch=$2
shift 2
pristine=${ARMBENCH_FRESH_ROOT:-/work/fresh/root}
scratch=${ARMBENCH_FRESH_SCRATCH:-/work/fresh/scratch.$$}
log=${ARMBENCH_FRESH_LOG:-$scratch.log}
[ -x "$pristine/bin/bash" ] || { echo "fresh_machine: $pristine: no chroot there (debootstrap bookworm)" >&2; exit 2; }
[ ! -e "$scratch" ] || { echo "fresh_machine: $scratch exists; remove it or choose another" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "fresh_machine: needs GNU time (/usr/bin/time, Debian package time)" >&2; exit 2; }

mounted=()
cleanup() {
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do umount -R -l "${mounted[i]}" 2>/dev/null || true; done
  if [ "${ARMBENCH_FRESH_KEEP:-0}" != 1 ]; then rm -rf --one-file-system "$scratch"; fi
}
trap cleanup EXIT

cp -a "$pristine" "$scratch"
# A clean clone: only what is committed on the branch, no build tree, no results, no ccache.
git clone -q --branch "$branch" --single-branch "$repo" "$scratch/armbench"
cp /etc/resolv.conf "$scratch/etc/resolv.conf"
# debootstrap's minbase writes no /etc/hosts; every installed Debian machine has one naming
# localhost (the job-array test's one-node cluster resolves it).
[ -e "$scratch/etc/hosts" ] || printf '127.0.0.1\tlocalhost\n::1\t\tlocalhost ip6-localhost ip6-loopback\n' >"$scratch/etc/hosts"
# As on any chroot or container: packages install without starting their daemons (munge,
# slurmd), which would outlive the measurement and hold the mounts.
printf '#!/bin/sh\nexit 101\n' >"$scratch/usr/sbin/policy-rc.d"
chmod +x "$scratch/usr/sbin/policy-rc.d"
# Recursive binds: /sys with its cgroup filesystem (slurmd of the job-array test needs it, as
# on a real machine), /dev with /dev/pts and /dev/shm.
for fs in proc sys dev; do
  mount --rbind "/$fs" "$scratch/$fs"
  mounted+=("$scratch/$fs")
done

commit=$(git -C "$scratch/armbench" rev-parse --short HEAD)
echo "fresh_machine: $repo $branch ($commit) in $scratch: $*" | tee "$log"
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
# GNU time (Debian package `time`, on the host): wall, and user and sys of the chroot's command
# and all its children.
status=0
/usr/bin/time -f '%e %U %S' -o "$scratch.time" chroot "$scratch" /usr/bin/env -i HOME=/root \
  PATH=/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 ARMBENCH_SETUP_TIMES=1 \
  /bin/bash -c 'cd /armbench && "$@"' bash "$@" >>"$log" 2>&1 || status=$?
read -r wall user sys < <(tail -1 "$scratch.time")
rm -f "$scratch.time"
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.1f", u + s }')
{
  echo "fresh_machine: exit $status; wall ${wall} s, CPU ${cpu} s (user ${user} + sys ${sys})"
  echo "fresh_machine: load average (1, 5, 15 min) before: $load_before; after: $load_after"
  grep -E '^setup: |tests passed|Total Test time' "$log" || true
} | tee -a "$log.summary"
exit "$status"
