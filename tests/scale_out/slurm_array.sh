#!/usr/bin/env bash
# The Slurm job array of docs/scaling-out.md on a real, private Slurm:
#   tests/scale_out/slurm_array.sh MHBENCH_BINARY
# As root, starts munged, slurmctld and slurmd on localhost from a generated
# configuration in a temporary folder (one node with this machine's CPUs, free
# ports), submits the doc's job.sh for a small study as an array of 4 and the
# doc's merge.sh chained with --dependency=afterok, waits (time-limited),
# compares the merged report with an unsharded run, then resubmits one array
# index and checks that it runs nothing. Every daemon started is stopped by
# PID on any exit. Exits 77 (skipped) where Slurm cannot run: not root, or
# slurm-wlm / munge / jq missing.
# MHBENCH_SLURM_TIME_LIMIT=S (default 90) bounds the whole test; MHBENCH_SLURM_KEEP=1
# keeps the temporary folder (logs, outputs) for a look.
set -euo pipefail
# shellcheck source=tests/scale_out/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

binary=${1:?usage: slurm_array.sh MHBENCH_BINARY}
[ -x "$binary" ] || fail "$binary: not an executable (build the mhbench target)"
[ "$(id -u)" -eq 0 ] || skip "Slurm's daemons need root here (run as root to test the job array)"
need munged mungekey slurmctld slurmd sbatch squeue scontrol scancel sinfo jq
binary=$(cd "$(dirname "$binary")" && pwd)/$(basename "$binary")

deadline=$((SECONDS + ${MHBENCH_SLURM_TIME_LIMIT:-90}))  # under ctest's TIMEOUT, so the trap always runs
tmp=$(mktemp -d /tmp/mhbench-slurm.XXXXXX)
chmod 755 "$tmp"  # munged wants its socket's directories traversable by all
daemons=()        # "name:pid" of every daemon started, stopped in reverse order

# Stop what this test started: its jobs, then each daemon by PID (TERM, then
# KILL after 10 s), then any process still using the temporary folder (a job
# step left behind by a killed slurmd).
cleanup() {
  local rc=$? i name pid n left stopped=()
  trap - EXIT INT TERM
  set +e  # clean up whatever fails
  cd /
  if [ -n "${SLURM_CONF:-}" ] && squeue -h >/dev/null 2>&1; then
    scancel --quiet --user=root 2>/dev/null || true
    for ((n = 0; n < 50; ++n)); do  # (a dead slurmd ends no job)
      [ -z "$(squeue -h 2>/dev/null)" ] || ! kill -0 "$(pid_of slurmd)" 2>/dev/null && break
      sleep 0.2
    done
  fi
  for ((i = ${#daemons[@]} - 1; i >= 0; --i)); do
    name=${daemons[i]%%:*} pid=${daemons[i]##*:}
    kill -TERM "$pid" 2>/dev/null || true
    for ((n = 0; n < 100; ++n)); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    if kill -0 "$pid" 2>/dev/null; then say "$name (pid $pid) ignored TERM: killing it"; kill -KILL "$pid" || true; fi
    wait "$pid" 2>/dev/null || true
    stopped+=("$name ($pid)")
  done
  ((${#stopped[@]} == 0)) || say "stopped ${stopped[*]}"
  # (one find, not a process per PID: forks are slow on a loaded machine)
  mapfile -t left < <({ find /proc/[0-9]*/cwd -maxdepth 0 \( -lname "$tmp" -o -lname "$tmp/*" \) 2>/dev/null
                        find /proc/[0-9]*/fd -mindepth 1 -maxdepth 1 -lname "$tmp/*" 2>/dev/null; } |
                      cut -d/ -f3 | sort -u | grep -vx "$$" || true)
  if ((${#left[@]})); then
    say "still using $tmp after the daemons stopped, killed: $(ps -o pid=,args= -p "${left[@]}" | tr '\n' ';')"
    kill -KILL "${left[@]}" 2>/dev/null || true
  fi
  if [ "$rc" -ne 0 ] && [ "$rc" -ne "$skip_code" ]; then
    for f in "$tmp"/log/*.log "$tmp"/work/slurm-*.out; do
      [ -s "$f" ] && { echo "---- $f (last lines)" >&2; tail -n 15 "$f" >&2; }
    done
  fi
  if [ -n "${MHBENCH_SLURM_KEEP:-}" ]; then say "kept $tmp"; else rm -rf "$tmp"; fi
  exit "$rc"
}
trap cleanup EXIT
trap 'say "interrupted"; exit 130' INT
trap 'say "terminated"; exit 143' TERM

# start NAME COMMAND...: a daemon in the foreground of a background job, so $!
# is the daemon's own PID.
start() {
  local name=$1; shift
  "$@" >"$tmp/log/$name.out" 2>&1 &
  daemons+=("$name:$!")
}

pid_of() { local d; for d in "${daemons[@]}"; do [ "${d%%:*}" = "$1" ] && echo "${d##*:}"; done; }

# alive: fail when a daemon started here has died.
alive() {
  local d
  for d in "${daemons[@]}"; do
    kill -0 "${d##*:}" 2>/dev/null || fail "${d%%:*} (pid ${d##*:}) died; see $tmp/log/${d%%:*}.out"
  done
}

# until_ok WHAT COMMAND...: poll COMMAND until it succeeds, failing at the deadline.
until_ok() {
  local what=$1; shift
  until "$@"; do
    alive
    ((SECONDS < deadline)) || fail "time limit reached waiting for $what"
    sleep 0.25
  done
}

port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

# ---- a private munge and Slurm, run from the temporary folder
mkdir -p "$tmp"/{log,state,spool,work}
cd "$tmp"
mkdir -m 755 "$tmp/munge"
mungekey --create --keyfile="$tmp/munge/munge.key" 2>"$tmp/log/mungekey.log" || fail "mungekey failed"
start munged munged --foreground --key-file="$tmp/munge/munge.key" --socket="$tmp/munge/socket" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/log/munged.log" --seed-file="$tmp/munge/seed"
until_ok "munged's socket" test -S "$tmp/munge/socket"

for ((try = 0; ; ++try)); do
  port=$((20000 + RANDOM % 20000))
  port_free "$port" && port_free $((port + 1)) && break
  ((try < 20)) || fail "no two free TCP ports found"
done
host=$(hostname -s)
export SLURM_CONF=$tmp/slurm.conf
cat >"$SLURM_CONF" <<EOF
ClusterName=mhbench-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/builtin
SchedulerParameters=kill_invalid_depend
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
MinJobAge=600
MailProg=/bin/true
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
start slurmctld slurmctld -D -f "$SLURM_CONF"
start slurmd slurmd -D -f "$SLURM_CONF"
node_idle() { [ "$(sinfo -h -N -o %T 2>/dev/null)" = idle ]; }
until_ok "the node to become idle" node_idle
say "munged, slurmctld and slurmd up (ports $port, $((port + 1))), node $host idle with $(nproc) CPUs"

# ---- the doc's scripts and a small study, in a work folder laid out as a checkout
work=$tmp/work
mkdir -p "$work/build/tools"
ln -s "$binary" "$work/build/tools/mhbench"
doc_block job.sh >"$work/job.sh"
doc_block merge.sh >"$work/merge.sh"
cd "$work"
study=$(block_study job.sh)
merged=$(block_merged merge.sh)
write_study "$study"

# wait_done JOBID: wait until JOBID (every task of an array) has left the queue,
# then fail unless each of its jobs COMPLETED with exit code 0.
wait_done() {
  gone() { [ -z "$(squeue -h -j "$1" 2>/dev/null)" ] && scontrol -o show job "$1" >/dev/null 2>&1; }
  until_ok "job $1" gone "$1"
  local bad
  bad=$(scontrol -o show job "$1" | grep -v 'JobState=COMPLETED .*ExitCode=0:0' || true)
  [ -z "$bad" ] || fail "job $1 did not complete: $(grep -o 'JobId=[^ ]*\|JobState=[^ ]*\|Reason=[^ ]*\|ExitCode=[^ ]*' <<<"$bad" | tr '\n' ' ')"
}
submit() { sbatch --parsable "$@" | cut -d';' -f1; }

shards=4
array=$(SHARDS=$shards submit --array=0-$((shards - 1)) --cpus-per-task=1 job.sh)
merge=$(submit --dependency=afterok:"$array" merge.sh)
say "submitted array job $array (4 shards) and merge job $merge (afterok)"
# meanwhile, the unsharded run (within the time limit)
limited "$binary" run "$study" --threads 2 --no-progress --out whole >/dev/null ||
  fail "the unsharded run failed or reached the time limit"
wait_done "$array"
wait_done "$merge"
same_results whole "$merged"
runs=$(wc -l <whole/runs.jsonl)
say "the merged report of the 4 shards holds the unsharded run's $runs results"

# A resubmitted array index skips its finished runs.
per_shard=$((runs / shards))
before=$(md5sum <out/shard2/runs.jsonl)
again=$(SHARDS=$shards submit --array=2 --cpus-per-task=1 job.sh)
wait_done "$again"
log=slurm-${again}_2.out
grep -qF "$per_shard runs selected, $per_shard already done, 0 run now" "$log" ||
  fail "the resubmitted shard 2 did not skip its $per_shard finished runs: $(cat "$log")"
[ "$(md5sum <out/shard2/runs.jsonl)" = "$before" ] || fail "the resubmitted shard 2 changed its run log"
say "the resubmitted index 2 ran nothing ($per_shard runs already done)"
say "passed"
