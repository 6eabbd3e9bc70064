#!/usr/bin/env bash
# scripts/slurm_campaign.sbatch on a real Slurm cluster: starts a private one-node cluster on this
# machine (its own munged, slurmctld and slurmd, configuration, ports and state, all under
# OUT_DIR), submits the cluster test campaign exactly as the sbatch script's header documents (a
# 2-task job array into one shared directory plus the dependent merge job), waits for the jobs
# and checks that the merged coverage.db holds the same content as the unsharded campaign's
# (tests/scripts/compare_coverage_db.py says which columns legitimately differ). This proves the
# job-array path (array task -> shard, the merge's dependency, the shared directory) works with
# Slurm itself, not only with --shard by hand.
# The daemons run in the foreground as children of this script and are stopped by their process
# ids in the EXIT trap, whatever happens (never by name: another cluster may run here).
# Needs root (slurmd runs jobs as their user) and the Debian packages slurm-wlm and munge
# (scripts/setup); otherwise it skips (exit 77).
# Usage: test_slurm.sh GRAPHGAIN SOURCE_DIR OUT_DIR
set -euo pipefail
gg="$1"; src="$2"; out="$3"
campaign="$src/tests/data/campaign_cluster.yaml"
runs=4                      # the campaign's runs (1 world x 2 methods x 2 seeds)
compare=(/usr/bin/python3 "$src/tests/scripts/compare_coverage_db.py")
export PATH="$PATH:/usr/sbin:/sbin"
budget_s=240                # the test after the lock, below the ctest TIMEOUT so that the trap runs

skip() { echo "SKIP: test_slurm: $*"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "needs root to run a Slurm cluster (munged, slurmctld, slurmd); run as root"
for tool in munged mungekey munge slurmctld slurmd sbatch squeue sinfo scontrol scancel; do
  command -v "$tool" >/dev/null || skip "$tool is not installed (scripts/setup installs slurm-wlm and munge)"
done

# Two invocations at once (e.g. ctest -L cluster while scripts/test runs) take turns: each
# starts by removing the output directory.
mkdir -p "$(dirname "$out")"
exec {lock_fd}>"$out.lock"
flock -w 120 "$lock_fd" || { echo "FAIL: test_slurm: $out.lock held for 120 s by another run" >&2; exit 1; }
start_s=$SECONDS
rm -rf "$out"; mkdir -p "$out"
out=$(cd "$out" && pwd)
scratch="$out/cluster"      # daemons' keys, sockets, configuration, state and logs
jobdir="$out/jobs"          # where the jobs are submitted from: their .out files
mkdir -p "$scratch/munge" "$scratch/state" "$scratch/spool" "$jobdir"
chmod 0755 "$scratch/munge"   # munged wants its socket's directory executable by everyone
conf="$scratch/slurm.conf"
sock="$scratch/munge/munge.socket"
node=$(hostname -s)

fail() { echo "FAIL: test_slurm: $*" >&2; exit 1; }
remaining() { echo $(( budget_s - (SECONDS - start_s) )); }
# Client commands never hang the test: every one has its own time limit.
sl() { timeout 30 "$@"; }

show_logs() {
  echo "---- job outputs ($jobdir) ----" >&2
  for f in "$jobdir"/*.out; do [ -e "$f" ] && { echo "== $f" >&2; tail -40 "$f" >&2; }; done
  [ -n "${jid:-}" ] && sl scontrol -o show job "$jid" >&2 2>&1 || true
  [ -n "${mjid:-}" ] && sl scontrol -o show job "$mjid" >&2 2>&1 || true
  for f in "$scratch"/slurmctld.log "$scratch"/slurmd.log "$scratch"/munged.log; do
    [ -e "$f" ] && { echo "== $f (last lines)" >&2; tail -25 "$f" >&2; }
  done
}

# Every process that carries this cluster's configuration in its environment: the jobs' steps
# (slurmstepd) and processes (submitted with --export=ALL). This script's own environment at
# its start (/proc/$$/environ) has no SLURM_CONF, and the trap unsets it before looking.
cluster_processes() {
  /usr/bin/python3 - "SLURM_CONF=$conf" <<'PY'
import os, sys
want = sys.argv[1].encode()
for p in os.listdir("/proc"):
    if p.isdigit() and int(p) != os.getpid():
        try:
            with open("/proc/%s/environ" % p, "rb") as f:
                if want in f.read().split(b"\0"):
                    print(p)
        except OSError:
            pass
PY
}

daemon_pids=()   # "name pid", in start order
stop_pid() {     # name pid: SIGTERM, then SIGKILL after 15 s
  local name=$1 pid=$2 i
  kill -0 "$pid" 2>/dev/null || return 0
  kill -TERM "$pid" 2>/dev/null || true
  for i in $(seq 1 150); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  if kill -0 "$pid" 2>/dev/null; then
    echo "test_slurm: $name ($pid) ignored SIGTERM, killing it" >&2
    kill -KILL "$pid" 2>/dev/null || true
  fi
  wait "$pid" 2>/dev/null || true
}
cleanup() {
  local rc=$? i entry left
  trap - EXIT INT TERM
  set +e
  [ $rc -ne 0 ] && [ $rc -ne 77 ] && show_logs
  # The jobs first, while slurmctld and slurmd still run to end them.
  if [ -n "${jid:-}${mjid:-}" ] && [ ${#daemon_pids[@]} -ge 3 ]; then
    sl scancel ${jid:-} ${mjid:-} 2>/dev/null
    for i in $(seq 1 100); do
      [ -z "$(sl squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.2
    done
  fi
  for (( i=${#daemon_pids[@]}-1; i>=0; i-- )); do
    entry=${daemon_pids[$i]}
    stop_pid ${entry% *} ${entry#* }
  done
  unset SLURM_CONF
  # Leftovers of this cluster's jobs (none unless a job outlived its daemons), by process id.
  left=$(cluster_processes | tr '\n' ' ')
  if [ -n "${left// }" ]; then
    echo "test_slurm: killing processes this cluster left: $left" >&2
    ps -o pid,args -p ${left// /,} >&2
    kill -KILL $left 2>/dev/null
    [ $rc -eq 0 ] && rc=1
  fi
  for entry in "${daemon_pids[@]}"; do
    if kill -0 "${entry#* }" 2>/dev/null; then
      echo "FAIL: test_slurm: ${entry% *} (${entry#* }) still runs" >&2
      [ $rc -eq 0 ] && rc=1
    fi
  done
  exit $rc
}
trap cleanup EXIT
trap 'echo "FAIL: test_slurm: interrupted (SIGINT)" >&2; exit 130' INT
trap 'echo "FAIL: test_slurm: terminated (SIGTERM)" >&2; exit 143' TERM

# 0. The script refuses an array that is not 1-N (task ids would not be shards 1..N), before
#    anything runs: run as a plain script with the variables Slurm sets for --array=0-1.
if bad=$(env CAMPAIGN="$campaign" OUT="$out/bad_array" GRAPHGAIN=/bin/false SLURM_ARRAY_TASK_ID=1 \
           SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_MAX=1 SLURM_ARRAY_TASK_COUNT=2 \
           bash "$src/scripts/slurm_campaign.sbatch" 2>&1); then
  fail "slurm_campaign.sbatch accepted the array 0-1"
fi
grep -q -- "--array=1-N" <<<"$bad" || fail "slurm_campaign.sbatch on the array 0-1 said: $bad"

# 1. The cluster. Ports: two free ones below the ephemeral range, so that no client's outgoing
#    connection takes them between this choice and the daemons' bind.
read -r ctl_port node_port < <(/usr/bin/python3 - <<'PY'
import random, socket
ports = []
while len(ports) < 2:
    p = random.randrange(20000, 30000)
    s = socket.socket()
    try:
        s.bind(("", p))
        if p not in ports:
            ports.append(p)
    except OSError:
        pass
    finally:
        s.close()
print(*ports)
PY
)
cpus=$(nproc)
# A little under the machine's memory, so that slurmd never finds less than configured (which
# would drain the node); CR_Core does not allocate memory anyway.
mem_mb=$(awk '/^MemTotal:/ {print int($2 / 1024 * 0.9)}' /proc/meminfo)
cat >"$conf" <<EOF
# A private one-node cluster of test_slurm.sh (generated; removed with the test's output).
ClusterName=ggtest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctl_port
SlurmdPort=$node_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
StateSaveLocation=$scratch/state
SlurmdSpoolDir=$scratch/spool
SlurmctldPidFile=$scratch/slurmctld.pid
SlurmdPidFile=$scratch/slurmd.pid
SlurmctldLogFile=$scratch/slurmctld.log
SlurmdLogFile=$scratch/slurmd.log
PlugStackConfig=$scratch/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
KillWait=5
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=gg Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
: >"$scratch/plugstack.conf"
export SLURM_CONF="$conf"   # sbatch, squeue, sinfo, scontrol, scancel and the jobs read it

mungekey --create --keyfile="$scratch/munge/munge.key"
munged --foreground --socket="$sock" --key-file="$scratch/munge/munge.key" \
  --pid-file="$scratch/munge/munged.pid" --seed-file="$scratch/munge/munged.seed" \
  >"$scratch/munged.log" 2>&1 {lock_fd}>&- &
munged_pid=$!
daemon_pids+=("munged $munged_pid")
for _ in $(seq 1 100); do
  munge -n -S "$sock" 2>/dev/null | unmunge -S "$sock" >/dev/null 2>&1 && break
  kill -0 "$munged_pid" 2>/dev/null || fail "munged exited: $(cat "$scratch/munged.log")"
  sleep 0.1
done
munge -n -S "$sock" | unmunge -S "$sock" >/dev/null || fail "munged does not answer on $sock"

slurmctld -D -f "$conf" >"$scratch/slurmctld.stderr" 2>&1 {lock_fd}>&- &
daemon_pids+=("slurmctld $!")
slurmd -D -f "$conf" -N "$node" >"$scratch/slurmd.stderr" 2>&1 {lock_fd}>&- &
daemon_pids+=("slurmd $!")
state=""
for _ in $(seq 1 120); do
  state=$(sl sinfo -h -n "$node" -o %t 2>/dev/null || true)
  [ "$state" = "idle" ] && break
  for entry in "${daemon_pids[@]}"; do
    kill -0 "${entry#* }" 2>/dev/null || fail "${entry% *} exited while the node came up"
  done
  sleep 0.5
done
[ "$state" = "idle" ] || fail "node $node is '$state', not idle, 60 s after slurmd started"
echo "cluster: node $node idle after $(( SECONDS - start_s )) s (slurmctld port $ctl_port, slurmd port $node_port, $cpus CPUs)"

# 2. The campaign unsharded, for the comparison (while nothing else runs).
"$gg" bench explore --campaign "$campaign" --out "$out/unsharded" --jobs 2 \
  >"$out/unsharded.log" 2>&1 || fail "unsharded campaign exited $?: $(cat "$out/unsharded.log")"

# 3. As the header of scripts/slurm_campaign.sbatch documents: graphgain on PATH, CAMPAIGN and
#    OUT exported, a job array of N tasks, then the merge depending on the whole array. The
#    script asks for 2 CPUs per task; a 1-CPU machine could never run it, so only there the
#    request is lowered on the command line.
export PATH="$(cd "$(dirname "$gg")" && pwd):$PATH"
export CAMPAIGN="$campaign" OUT="$out/campaign"
small=()
[ "$cpus" -lt 2 ] && small=(--cpus-per-task=1)
cd "$jobdir"
jid=$(sl sbatch --parsable --array=1-2 "${small[@]}" --export=ALL "$src/scripts/slurm_campaign.sbatch") \
  || fail "sbatch of the array failed"
jid=${jid%%;*}
mjid=$(sl sbatch --parsable --dependency=afterany:$jid --export=ALL --wrap \
  'graphgain bench merge --campaign "$CAMPAIGN" --out "$OUT"') || fail "sbatch of the merge failed"
mjid=${mjid%%;*}
echo "submitted: array job $jid (2 tasks), merge job $mjid (afterany:$jid)"

# 4. Wait for every job to end (squeue -t all lists ended jobs too, until MinJobAge), then check
#    how each ended.
ended_states="COMPLETED FAILED CANCELLED TIMEOUT NODE_FAIL OUT_OF_MEMORY PREEMPTED BOOT_FAIL DEADLINE"
while :; do
  states=$(sl squeue -h -t all -j "$jid,$mjid" -o %T 2>/dev/null || echo "squeue-failed")
  busy=0
  for s in $states; do [[ " $ended_states " == *" $s "* ]] || busy=1; done
  [ $busy -eq 0 ] && [ "$(wc -w <<<"$states")" -eq 3 ] && break
  [ "$(remaining)" -gt 0 ] || fail "jobs not ended after ${budget_s} s: $(echo $states)"
  for entry in "${daemon_pids[@]}"; do
    kill -0 "${entry#* }" 2>/dev/null || fail "${entry% *} exited while the jobs ran"
  done
  sleep 1
done
echo "jobs: done after $(( SECONDS - start_s )) s"
ended=$(sl scontrol -o show job "$jid" && sl scontrol -o show job "$mjid") || fail "scontrol show job"
n_done=$(grep -c 'JobState=COMPLETED .*ExitCode=0:0' <<<"$ended" || true)
[ "$n_done" -eq 3 ] || fail "expected 2 array tasks and the merge COMPLETED with exit 0:0, got:
$(grep -o 'JobId=[^ ]*\|ArrayTaskId=[^ ]*\|JobState=[^ ]*\|ExitCode=[^ ]*' <<<"$ended" | paste -sd' ')"
for i in 1 2; do
  f="$jobdir/graphgain-campaign-${jid}_$i.out"
  [ -s "$f" ] || fail "no output $f of array task $i"
  grep -q "2 of shard $i/2: 0 recorded before, 2 now (0 failed)" "$f" \
    || fail "array task $i did not run its shard $i/2: $(cat "$f")"
done
grep -q "database: .*($runs runs" "$jobdir/slurm-$mjid.out" \
  || fail "merge job output: $(cat "$jobdir/slurm-$mjid.out")"

# 5. The merged database = the unsharded one.
"${compare[@]}" "$out/unsharded/coverage.db" "$out/campaign/coverage.db" "$runs" \
  || fail "merged coverage.db of the Slurm jobs differs from the unsharded campaign's"
echo "slurm: ok ($(( SECONDS - start_s )) s)"
