#!/usr/bin/env bash
# Runs deploy/slurm/pararoll-shards.sbatch on a real single-node Slurm on this machine: starts
# munged, slurmctld and slurmd on localhost from a throw-away configuration, submits the shard
# array and the dependent merge, waits for both, and compares the merged summary with a single
# `pararoll simulate` run byte for byte. Everything it starts is stopped on exit.
#
#   deploy/slurm/selftest.sh [--install] [--shards N] [--config FILE.toml]
#
# Needs: root (slurmd runs jobs as the submitting user and the daemons use their own state
# directories under a temporary folder); the Debian packages slurmd, slurmctld and munge
# (`--install` runs apt-get for them); a pararoll binary ($PARAROLL_CLI, else
# target/release/pararoll, built here if missing). Ports 6817 and 6818 on localhost must be free.
# It takes about a minute on a 2-core machine (docs/deploy.md).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
SHARDS=4
CONFIG="$ROOT/examples/simulate_roll_filter.toml"
INSTALL=0
while [[ $# -gt 0 ]]; do
    case "$1" in
        --install) INSTALL=1 ;;
        --shards) SHARDS="$2"; shift ;;
        --config) CONFIG="$(cd "$(dirname "$2")" && pwd)/$(basename "$2")"; shift ;;
        *) echo "selftest: unknown argument $1 (allowed --install, --shards N, --config FILE)" >&2; exit 2 ;;
    esac
    shift
done
if ! [[ "$SHARDS" =~ ^[1-9][0-9]*$ ]]; then
    echo "selftest: --shards must be a positive integer, got $SHARDS" >&2
    exit 2
fi
if [[ "$(id -u)" != 0 ]]; then
    echo "selftest: run as root (the Slurm daemons are started here)" >&2
    exit 2
fi
if [[ "$INSTALL" == 1 ]]; then
    apt-get update -q >/dev/null
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q slurmd slurmctld munge >/dev/null
fi
for tool in munged slurmctld slurmd sbatch sinfo squeue sacct; do
    if ! command -v "$tool" >/dev/null; then
        echo "selftest: $tool is missing; install the packages slurmd, slurmctld and munge (or pass --install)" >&2
        exit 2
    fi
done

CLI="${PARAROLL_CLI:-$ROOT/target/release/pararoll}"
if [[ ! -x "$CLI" ]]; then
    (cd "$ROOT" && cargo build --release -q -p pararoll-cli)
fi
CLI="$(cd "$(dirname "$CLI")" && pwd)/$(basename "$CLI")"

WORK="$(mktemp -d /tmp/pararoll-slurm.XXXXXX)"
PIDS=()
cleanup() {
    local rc=$?
    scancel --full --quiet -u root 2>/dev/null || true
    for pid in "${PIDS[@]}"; do kill "$pid" 2>/dev/null || true; done
    sleep 1
    for pid in "${PIDS[@]}"; do kill -9 "$pid" 2>/dev/null || true; done
    if [[ $rc != 0 ]]; then
        echo "selftest: FAILED (rc $rc); daemon logs:" >&2
        tail -n 20 "$WORK"/*.log >&2 2>/dev/null || true
    fi
    rm -rf "$WORK"
    exit $rc
}
trap cleanup EXIT
START=$(date +%s)

# munge: a fresh key and socket of our own.
mkdir -p "$WORK/munge"
dd if=/dev/urandom of="$WORK/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$WORK/munge/munge.key"
munged --force --key-file="$WORK/munge/munge.key" --socket="$WORK/munge/socket" \
    --pid-file="$WORK/munge/munged.pid" --log-file="$WORK/munged.log" --seed-file="$WORK/munge/seed"
PIDS+=("$(cat "$WORK/munge/munged.pid")")

NODE="$(hostname -s)"
CPUS="$(nproc)"
mkdir -p "$WORK/state" "$WORK/spool" "$WORK/out"
cat > "$WORK/slurm.conf" <<EOF
ClusterName=pararoll-selftest
SlurmctldHost=$NODE(127.0.0.1)
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$WORK/munge/socket
CredType=cred/munge
StateSaveLocation=$WORK/state
SlurmdSpoolDir=$WORK/spool
SlurmctldPidFile=$WORK/slurmctld.pid
SlurmdPidFile=$WORK/slurmd.pid
SlurmctldLogFile=$WORK/slurmctld.log
SlurmdLogFile=$WORK/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
ReturnToService=2
MpiDefault=none
NodeName=$NODE NodeAddr=127.0.0.1 CPUs=$CPUS State=UNKNOWN
PartitionName=selftest Nodes=$NODE Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
EOF
export SLURM_CONF="$WORK/slurm.conf"
slurmctld -f "$SLURM_CONF" -i
slurmd -f "$SLURM_CONF"
for _ in $(seq 1 60); do
    [[ -s "$WORK/slurmctld.pid" && -s "$WORK/slurmd.pid" ]] && break
    sleep 0.5
done
PIDS+=("$(cat "$WORK/slurmctld.pid")" "$(cat "$WORK/slurmd.pid")")
for _ in $(seq 1 60); do
    state="$(sinfo -h -N -o %t 2>/dev/null || true)"
    [[ "$state" == idle* ]] && break
    sleep 1
done
if [[ "$state" != idle* ]]; then
    echo "selftest: the node did not come up (state '${state:-none}')" >&2
    exit 1
fi
echo "selftest: single-node Slurm up ($(sinfo -h -o '%P %D %c' | head -1) cpus), $SHARDS shards of $CONFIG"

# The shard array and its merge, as docs/deploy.md submits them; each shard task gets one CPU
# so that two run at once on two cores.
BIN="$(dirname "$CLI")"
cd "$WORK"
ARRAY=$(sbatch --parsable --array=0-$((SHARDS - 1)) --cpus-per-task=1 \
    --export=ALL,PATH="$BIN:$PATH",CONFIG="$CONFIG",SHARDS="$SHARDS",OUT="$WORK/out" \
    "$ROOT/deploy/slurm/pararoll-shards.sbatch")
echo "selftest: array job $ARRAY submitted; merge waits on it"
sbatch --parsable --wait --dependency=afterok:"$ARRAY" --cpus-per-task=1 \
    --export=ALL,PATH="$BIN:$PATH",OUT="$WORK/out",MERGE=1 \
    "$ROOT/deploy/slurm/pararoll-shards.sbatch" >/dev/null
for i in $(seq 0 $((SHARDS - 1))); do
    if [[ ! -s "$WORK/out/part-$i.json" ]]; then
        echo "selftest: shard $i wrote no part-$i.json" >&2
        cat "$WORK"/pararoll-"$ARRAY"_"$i".log >&2 2>/dev/null || true
        exit 1
    fi
done

"$CLI" simulate --config "$CONFIG" > "$WORK/single.json"
if cmp -s "$WORK/out/summary.json" "$WORK/single.json"; then
    echo "selftest: passed: the merge of $SHARDS Slurm shards equals the single run byte for byte ($(wc -c < "$WORK/single.json") bytes, $(( $(date +%s) - START )) s)"
else
    echo "selftest: the merged summary differs from the single run" >&2
    diff <(head -c 2000 "$WORK/out/summary.json") <(head -c 2000 "$WORK/single.json") >&2 || true
    exit 1
fi
