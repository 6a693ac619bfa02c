#!/usr/bin/env bash
# scripts/slurm/campelo-batch.sbatch on a real Slurm: a one-node cluster on this machine
# (Debian's slurm-wlm and munge; slurmctld + slurmd with a configuration written here,
# proctrack/linuxproc, its own munge socket and key, free ports), a 4-task job array over an
# 8-job manifest and the merge job after it; then the merged index must list every job once,
# each image valid. Exit 77 (skipped, said why) when not root or Slurm is not installed.
# Usage: slurm_test.sh CAMPELO SOURCE_DIR
set -euo pipefail
campelo=$(realpath "$1")
source_dir=$(realpath "$2")
skip() { echo "slurm test skipped: $*"; exit 77; }
[[ $(id -u) == 0 ]] || skip "slurmd must run as root"
for tool in sbatch squeue sinfo slurmctld slurmd munged mungekey; do
  command -v "$tool" > /dev/null || skip "$tool not installed (apt-get install slurm-wlm munge)"
done

work=$(mktemp -d)
chmod 755 "$work"
pids=()
cleanup() {
  scancel --quiet --user=root > /dev/null 2>&1 || true
  for pid in "${pids[@]}"; do kill "$pid" 2> /dev/null || true; done
  sleep 1
  for pid in "${pids[@]}"; do kill -9 "$pid" 2> /dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  for log in "$work"/*.log "$work"/slurm-logs/*; do [[ -f $log ]] && { echo "--- $log"; tail -20 "$log"; }; done
  exit 1
}

free_port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
ctld_port=$(free_port)
slurmd_port=$(free_port)
mkdir -p "$work/state" "$work/spool" "$work/munge"
chmod 700 "$work/munge"

# munge: a fresh key and a private socket (root, hence --force).
mungekey --create --keyfile="$work/munge/munge.key" > /dev/null
munged --force --socket="$work/munge/socket" --key-file="$work/munge/munge.key" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munged.log" --seed-file="$work/munge/seed" \
  || fail "munged did not start"
pids+=("$(cat "$work/munge/munged.pid")")

cpus=$(nproc)
export SLURM_CONF=$work/slurm.conf
cat > "$SLURM_CONF" <<EOF
ClusterName=campelo-test
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
NodeName=campelo-node NodeHostname=$(hostname -s) NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=campelo-node Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -D -i > "$work/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -N campelo-node > "$work/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 60); do
  state=$(sinfo -h -N -o %t 2> /dev/null || true)
  [[ $state == idle* ]] && break
  sleep 1
done
[[ ${state:-} == idle* ]] || fail "the node did not come up (state '${state:-none}')"

# 8 jobs: the built-in scene × a 4-frame turntable × two styles.
cd "$work"
cat > manifest.json << 'JSON'
{"output": "out/{style}/{frame}.png", "size": [96, 80], "meshes": [{"name": "scene"}],
 "styles": ["paper", "campelo"], "views": [{"name": "turn", "turntable": {"frames": 4, "elevation": 10}}]}
JSON
submitted=$(CAMPELO=$campelo bash "$source_dir/scripts/slurm/campelo-batch.sbatch" manifest.json 4) ||
  fail "submission failed: $submitted"
echo "slurm: $submitted"
for _ in $(seq 240); do
  [[ -z $(squeue -h -o %i 2> /dev/null) ]] && break
  sleep 1
done
[[ -z $(squeue -h -o %i) ]] || fail "jobs still queued after 240 s: $(squeue)"
[[ -f index.json ]] || fail "the merge job wrote no index.json"
python3 - index.json << 'PY' || fail "the merged index is wrong"
import hashlib, json, subprocess, sys
index = json.load(open(sys.argv[1]))
jobs = sorted(j["job"] for j in index["jobs"])
assert jobs == list(range(8)), f"jobs listed: {jobs}"
for j in index["jobs"]:
    assert hashlib.sha256(open(j["output"], "rb").read()).hexdigest() == j["output_sha256"]
    info = subprocess.run(["oiiotool", "--info", j["output"]], capture_output=True, text=True).stdout
    assert "96 x   80" in info, (j["output"], info)
print(f"slurm: merged index lists {len(jobs)} jobs once each, images valid")
PY
for i in 1 2 3 4; do [[ -f index.shard-$i-of-4.json ]] || fail "shard $i left no index"; done
echo "slurm test: passed"
