#!/usr/bin/env bash
# ctest label `slurm`: `surge campaign --engine slurm` against a real single-node Slurm on
# localhost, with the fake tools (fake_surge.sh), 4 short cases: 2 scales x (breaking + one
# boulder case), so the boulder arrays wait on their breaking tasks (afterok:JOB_TASK).
# Needs Debian slurm-wlm and munge (scripts/setup.sh installs them); installs nothing.
# Everything lives under a temp dir (own munged socket and key copy, non-default ports);
# the daemons are stopped whatever happens (trap).
# Usage: slurm_test.sh SURGE_EXECUTABLE
set -euo pipefail
surge="${1:?usage: slurm_test.sh SURGE_EXECUTABLE}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
for tool in munged slurmctld slurmd sbatch squeue sinfo; do
  command -v "$tool" >/dev/null || { echo "slurm_test: $tool not found: install Debian slurm-wlm and munge (scripts/setup.sh)" >&2; exit 1; }
done

tmp="$(mktemp -d /tmp/surge-slurm-XXXXXX)"
chmod 700 "$tmp"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  if [ "${KEEP_SLURM_TEST:-0}" = 1 ]; then echo "slurm_test: kept $tmp"; else rm -rf "$tmp"; fi
}
trap cleanup EXIT
fail() {
  echo "slurm_test: FAIL: $*" >&2
  for f in "$tmp"/slurmctld.log "$tmp"/slurmd.log "$tmp"/munged.log; do
    [ -f "$f" ] && { echo "--- $f (last lines)" >&2; tail -n 20 "$f" >&2; }
  done
  exit 1
}

# munge: our own daemon and socket, the system key or a generated one.
mkdir -p "$tmp/munge"
chmod 711 "$tmp/munge"
if [ -r /etc/munge/munge.key ]; then
  cp /etc/munge/munge.key "$tmp/munge/munge.key"
else
  dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
fi
chmod 600 "$tmp/munge/munge.key"
munged --foreground --force --socket="$tmp/munge/socket" --key-file="$tmp/munge/munge.key" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munged.log" --seed-file="$tmp/munge/seed" \
  >"$tmp/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$tmp/munge/socket" ] && break; sleep 0.1; done
[ -S "$tmp/munge/socket" ] || fail "munged did not start"

# slurm.conf: this host only, no cgroups, no accounting, state under $tmp.
host="$(hostname -s)"
port=$((20000 + RANDOM % 20000))
mkdir -p "$tmp/state" "$tmp/spool"
cat > "$tmp/slurm.conf" <<CONF
ClusterName=surgetest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
MinJobAge=30
SchedulerParameters=defer_batch
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -D -i -f "$SLURM_CONF" >"$tmp/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >"$tmp/slurmd.out" 2>&1 &
pids+=($!)
state=""
for _ in $(seq 60); do
  state="$(sinfo -h -o '%t' 2>/dev/null || true)"
  [ "$state" = "idle" ] && break
  sleep 0.5
done
[ "$state" = "idle" ] || fail "the node did not come up idle (sinfo: '$state')"

# The mini campaign: base flume2d_coarse.xml, B111 at X_B0 = X_b, scales 1 and 20.
cat > "$tmp/study.xml" <<STUDY
<study name="slurmtest">
  <basecase file="$root/examples/flume2d_coarse.xml"/>
  <slope toex="1.65" toez="0" gradient="0.1"/>
  <boulder name="B111" length="0.01" width="0.01" height="0.01" density="2015" kfric="0.6"/>
  <positions ratios="1.0"/>
  <scales values="1 20"/>
  <run breaking_tmax="1" boulder_tmax="1"/>
</study>
STUDY
export SURGE_EXE="$here/fake_surge.sh" FAKE_SURGE_LOG="$tmp/calls.log" SURGE_CAMPAIGN_POLL=1
out="$tmp/campaign"
timeout 240 "$surge" campaign "$tmp/study.xml" --engine slurm -o "$out" --no-plot >"$tmp/campaign.out" 2>&1 \
  || { cat "$tmp/campaign.out" >&2; fail "surge campaign --engine slurm failed"; }
cat "$tmp/campaign.out"

grep -q -- "--dependency=afterok:[0-9]*_1 " "$tmp/campaign.out" || fail "scale 20's boulder array does not wait on breaking task 1"
expected="boulder,scale,xb0_over_xb,xb0 [m],displacement [m],displacement_over_S [m],mode,wall_time [s],final_speed [m/s],still_moving,run
B111,1,1,2,0.05,0.05,sliding,1.5,0,no,scale_1/B111_r1
B111,20,1,40,0.05,0.0025,sliding,1.5,0,no,scale_20/B111_r1"
[ "$(cat "$out/results.csv")" = "$expected" ] || fail "results.csv is
$(cat "$out/results.csv")
expected
$expected"
for id in scale_1/breaking scale_20/breaking scale_1/B111_r1 scale_20/B111_r1; do
  [ -f "$out/$id/DONE" ] || fail "$id has no DONE marker"
  grep -q "campaign: case $id done" "$out/$id/case.log" || fail "$id: its case.log does not say done"
done
[ "$(wc -l < "$tmp/calls.log")" -eq 13 ] || fail "expected 13 tool calls, got $(wc -l < "$tmp/calls.log")"

# Rerun: everything is done, nothing is submitted.
"$surge" campaign "$tmp/study.xml" --engine slurm -o "$out" --no-plot >"$tmp/again.out" 2>&1 \
  || { cat "$tmp/again.out" >&2; fail "rerun failed"; }
grep -q "4 cases (4 already done)" "$tmp/again.out" || fail "rerun did not skip the 4 cases"
! grep -q "sbatch" "$tmp/again.out" || fail "rerun submitted jobs"
echo "slurm_test: OK"
