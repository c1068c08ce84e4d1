#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The Slurm recipe of docs/experiment.md ("On a Slurm cluster") against a
# real Slurm: a throwaway single-node cluster (munged, slurmctld and slurmd
# from Debian's munge and slurm-wlm, everything in a temporary directory,
# ports probed free), a `biimaps sweep --emit-slurm` array of 4 tasks and
# its merge job. The first submission runs through a wrapper that fails
# shard 2: the other parts are written and the merge waits on a
# dependency that can never be met. The second submission must run only
# shard 2, and the merged CSV must be byte-identical to the one-process
# sweep. Torn down on exit, whatever happens; every wait is bounded.
#
# Usage: slurm_test.sh BIIMAPS_BINARY SOURCE_DIR. Skips (exit 77) only when
# the Slurm or munge binaries are absent.
set -euo pipefail

biimaps=$(readlink -f "$1")
plan="$(readlink -f "$2")/plans/mcm-4auv.xml"
for tool in munged mungekey slurmctld slurmd sbatch squeue scontrol scancel sinfo; do
  if ! command -v "$tool" >/dev/null 2>&1 && [ ! -x "/usr/sbin/$tool" ]; then
    echo "SKIP: $tool is not installed (scripts/install-deps.sh installs slurm-wlm and munge)"
    exit 77
  fi
done
export PATH="$PATH:/usr/sbin"

tmp=$(mktemp -d /tmp/biimaps-slurm.XXXXXX)
pids=()
# Cancels this cluster's jobs, stops its daemons (by their process ids)
# and removes the directory; on failure, shows the logs first.
teardown() {
  local rc=$?
  set +e
  if [ -n "${SLURM_CONF:-}" ] && [ -f "$SLURM_CONF" ]; then
    timeout 10 scancel --quiet --user="$(id -un)" 2>/dev/null
    for _ in $(seq 1 20); do
      [ -z "$(timeout 5 squeue -h 2>/dev/null)" ] && break
      sleep 0.5
    done
  fi
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 1 20); do kill -0 "$pid" 2>/dev/null || break; sleep 0.25; done
    kill -9 "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
  done
  if [ "$rc" -ne 0 ]; then
    for log in "$tmp"/log/*.log "$tmp"/array/logs/* "$tmp"/study/logs/*; do
      [ -f "$log" ] && { echo "--- $log"; tail -n 30 "$log"; }
    done
  fi
  rm -rf "$tmp"
  exit "$rc"
}
trap teardown EXIT
trap 'exit 1' INT TERM

fail() { echo "FAIL: $*" >&2; exit 1; }

# A TCP port nobody listens on, from a range unlike Slurm's 6817-6819.
free_port() {
  local port
  for _ in $(seq 1 50); do
    port=$((20000 + RANDOM % 20000))
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then
      echo "$port"
      return
    fi
  done
  fail "no free port found"
}

mkdir -p "$tmp/munge" "$tmp/ctld" "$tmp/spool" "$tmp/log"
chmod 700 "$tmp/munge"
timeout 10 mungekey --create --keyfile="$tmp/munge/munge.key" --force
chmod 600 "$tmp/munge/munge.key"
socket="$tmp/munge/munge.socket"
munged --foreground --force --key-file="$tmp/munge/munge.key" \
  --socket="$socket" --pid-file="$tmp/munge/munged.pid" \
  --seed-file="$tmp/munge/munged.seed" --log-file="$tmp/log/munged.log" \
  >>"$tmp/log/munged.log" 2>&1 &
pids+=($!)
for _ in $(seq 1 40); do [ -S "$socket" ] && break; sleep 0.25; done
[ -S "$socket" ] || fail "munged did not start"

host=$(hostname -s)
user=$(id -un)
ctld_port=$(free_port)
slurmd_port=$(free_port)
[ "$ctld_port" != "$slurmd_port" ] || slurmd_port=$((ctld_port + 1))
export SLURM_CONF="$tmp/slurm.conf"
# No cgroups, no accounting, no systemd: process tracking by the process
# tree, every daemon and state file in $tmp.
cat >"$SLURM_CONF" <<EOF
ClusterName=biimaps-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$tmp/ctld
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=10 State=UP
EOF
# Nothing of an enclosing Slurm job may leak into ours.
for var in $(compgen -e | grep '^SLURM_' | grep -v '^SLURM_CONF$' || true); do unset "$var"; done
slurmctld -D -i -f "$SLURM_CONF" >>"$tmp/log/slurmctld.log" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >>"$tmp/log/slurmd.log" 2>&1 &
pids+=($!)
for _ in $(seq 1 60); do
  state=$(timeout 5 sinfo -h -o %T 2>/dev/null || true)
  [ "$state" = "idle" ] && break
  sleep 0.5
done
[ "$state" = "idle" ] || fail "the node did not come up (state '$state')"

# The sweep, its one-process CSV, and its job array.
sweep=(--systems biimaps,stoplight --vehicles 2,3 --comm 1.0,0.3 --trials 2 --seed 5)
"$biimaps" sweep "$plan" "${sweep[@]}" --jobs 1 -o "$tmp/whole.csv"
"$biimaps" sweep "$plan" "${sweep[@]}" --emit-slurm "$tmp/array" --shards 4 >/dev/null
parts="$tmp/array/parts"

# Prints the state of job $1 (COMPLETED, PENDING, ...).
job_state() {
  timeout 5 scontrol show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | head -n 1 | cut -d= -f2
}
# Waits (at most $2 seconds) until job $1 is in one of states $3 (a regex).
wait_for() {
  local deadline=$((SECONDS + $2)) state=""
  while [ "$SECONDS" -lt "$deadline" ]; do
    state=$(job_state "$1")
    [[ "$state" =~ ^($3)$ ]] && return 0
    sleep 0.5
  done
  fail "job $1 is '$state' after $2 s, not $3"
}
# The merge job's id from submit.sh's output ($1).
merge_job() { sed -n 's/^submit: merge job \([0-9]*\) .*/\1/p' <<<"$1"; }
array_job() { sed -n 's/^submit: array job \([0-9]*\),.*/\1/p' <<<"$1"; }

# 1. Through a wrapper that fails shard 2: parts 0, 1 and 3 are written,
# the merge never runs (afterok), and results.csv does not appear.
cat >"$tmp/failing-biimaps" <<EOF
#!/bin/bash
for arg in "\$@"; do [ "\$arg" = 2/4 ] && { echo "shard 2 fails" >&2; exit 3; }; done
exec "$biimaps" "\$@"
EOF
chmod +x "$tmp/failing-biimaps"
out=$(BIIMAPS="$tmp/failing-biimaps" timeout 30 "$tmp/array/submit.sh")
echo "$out"
grep -q "^submit: array job [0-9]*, shards 0,1,2,3 of 0-3$" <<<"$out" || fail "first submission: $out"
array=$(array_job "$out")
merge=$(merge_job "$out")
for i in 0 1 2 3; do wait_for "${array}_$i" 60 "COMPLETED|FAILED"; done
[ "$(job_state "${array}_2")" = FAILED ] || fail "shard 2 did not fail"
wait_for "$merge" 30 PENDING
# The controller marks the dependency on its next scheduling pass.
reason=""
for _ in $(seq 1 60); do
  reason=$(timeout 5 scontrol show job "$merge" | grep -o 'Reason=[A-Za-z]*' || true)
  [ "$reason" = Reason=DependencyNeverSatisfied ] && break
  sleep 0.5
done
[ "$reason" = Reason=DependencyNeverSatisfied ] ||
  fail "the merge job does not wait on the failed task: $reason"
timeout 10 scancel "$merge"
for i in 0 1 3; do [ -s "$parts/part-$i.csv" ] || fail "part $i was not written"; done
[ ! -e "$parts/part-2.csv" ] || fail "the failed shard left a part"
[ ! -e "$tmp/array/results.csv" ] || fail "results.csv without every shard"
before=$(stat -c '%i %Y' "$parts"/part-{0,1,3}.csv)

# 2. Resubmitted: only shard 2 runs; the merge writes the whole CSV.
out=$(timeout 30 "$tmp/array/submit.sh")
echo "$out"
grep -q "^submit: array job [0-9]*, shards 2 of 0-3$" <<<"$out" || fail "second submission: $out"
wait_for "$(array_job "$out")_2" 60 COMPLETED
wait_for "$(merge_job "$out")" 60 "COMPLETED|FAILED"
[ "$(job_state "$(merge_job "$out")")" = COMPLETED ] || fail "the merge job failed"
[ "$(stat -c '%i %Y' "$parts"/part-{0,1,3}.csv)" = "$before" ] ||
  fail "the complete parts were rewritten"
cmp "$tmp/whole.csv" "$tmp/array/results.csv" ||
  fail "the merged CSV differs from the one-process sweep"
grep -q '<svg' "$tmp/array/chart.svg" || fail "no chart"

# 3. Nothing left to run: only the merge is submitted, and it agrees.
out=$(timeout 30 "$tmp/array/submit.sh")
grep -q '^submit: every shard has its part$' <<<"$out" || fail "third submission: $out"
wait_for "$(merge_job "$out")" 60 COMPLETED
cmp "$tmp/whole.csv" "$tmp/array/results.csv" || fail "the re-merged CSV differs"
# 4. A study over generated plans as a 2-task array: the merge writes the
# one-process study's summary, runs CSV and chart.
study=(--plans 3 --family-seed 2 --systems biimaps,stoplight --vehicles 2 --comm 1.0,0.5 --trials 2)
"$biimaps" study "${study[@]}" --jobs 1 -o "$tmp/summary.csv" --runs-csv "$tmp/runs.csv" \
  --plot "$tmp/study.svg" >"$tmp/table.txt"
"$biimaps" study "${study[@]}" --emit-slurm "$tmp/study" --shards 2 \
  --runs-csv "$tmp/study/runs.csv" >/dev/null
out=$(timeout 30 "$tmp/study/submit.sh")
echo "$out"
grep -q "^submit: array job [0-9]*, shards 0,1 of 0-1$" <<<"$out" || fail "study submission: $out"
wait_for "$(merge_job "$out")" 90 "COMPLETED|FAILED"
[ "$(job_state "$(merge_job "$out")")" = COMPLETED ] || fail "the study's merge job failed"
cmp "$tmp/summary.csv" "$tmp/study/summary.csv" || fail "the merged summary differs"
cmp "$tmp/runs.csv" "$tmp/study/runs.csv" || fail "the merged runs CSV differs"
cmp "$tmp/study.svg" "$tmp/study/chart.svg" || fail "the merged chart differs"
cmp "$tmp/table.txt" "$tmp/study/logs/merge.out" || fail "the merge's table differs"
echo "slurm_test: OK (4-task sweep array, a failed shard rerun alone, merged CSV byte-identical; 2-task study array, merged files byte-identical)"
