#!/bin/bash
# gelview sweep --sbatch on a one-node Slurm cluster that this test starts and stops (munged,
# slurmctld and slurmd as root, every file under a temporary folder): the collected CSV
# equals the in-process sweep's, also when the array must be smaller than the points
# (MaxArraySize, read from scontrol) and when the paths hold a '%'. Skipped (exit 77) unless root with slurm-wlm and munge.
# Usage: sweep_slurm.sh GELVIEW PRESETS_DIR
set -u
gelview=$(cd "$(dirname "$1")" && pwd)/$(basename "$1") presets=$(cd "$2" && pwd)
for tool in munged slurmctld slurmd sbatch sinfo; do
    command -v $tool >/dev/null || { echo "$tool not found (apt-get install slurm-wlm munge)"; exit 77; }
done
[ "$(id -u)" -eq 0 ] || { echo "not root: the cluster's daemons need root"; exit 77; }
work=$(mktemp -d)
chmod 755 "$work"
. "$(cd "$(dirname "$0")" && pwd)/checks.sh"
stop_cluster() {  # only the daemons this test started, by their pid files
    for f in slurmd slurmctld munged; do
        [ -s "$work/$f.pid" ] && kill "$(cat "$work/$f.pid")" 2>/dev/null
    done
    sleep 0.5
    rm -rf "$work"
}
trap stop_cluster EXIT
cd "$work" || exit 1
host=$(hostname -s)
port=$((20000 + $$ % 20000))
mkdir -p state spool munge
dd if=/dev/urandom of=munge/munge.key bs=1024 count=1 2>/dev/null
chmod 700 munge
chmod 400 munge/munge.key
munged --force --key-file="$work/munge/munge.key" --socket="$work/munge/socket" \
    --pid-file="$work/munged.pid" --log-file="$work/munged.log" --seed-file="$work/munge/seed"
cat >slurm.conf <<CONF
ClusterName=gelview-test
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge/socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
SlurmctldTimeout=10
SlurmdTimeout=10
MaxArraySize=5
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
t0=$(date +%s.%N)
slurmctld -f "$SLURM_CONF" && slurmd -f "$SLURM_CONF"
for _ in $(seq 100); do
    sinfo -h -o %T 2>/dev/null | grep -q idle && break
    sleep 0.2
done
echo "node up after $(echo "$(date +%s.%N) - $t0" | bc) s"
check "slurm: the node is up" eval 'sinfo -h -o %T | grep -q idle || { tail -5 slurmctld.log slurmd.log; false; }'

printf '[sweep]\npreset = %s\n[set]\nrun.t_end = 1.5\n[axes]\nacid.phi_i = 6e-5:6e-3:3 log\nmodel.r = 1250:125000:3 log\n' \
    "$presets/strong_acid_1d" >small.ini
"$gelview" sweep --quiet small.ini </dev/null 2>err
status=$?
check "in-process: exit 0" status_is 0
# the parts in a folder whose name Slurm would expand: %A is the array's job id
mkdir 'out%A'
"$gelview" sweep --sbatch --output 'out%A/slurm.csv' small.ini </dev/null >job.sh 2>err
status=$?
check "sbatch script: exit 0" status_is 0
check "sbatch script: MaxArraySize 5 read from scontrol: an array of 4 tasks" \
    grep -q '^#SBATCH --array=1-4$' job.sh
check "sbatch script: says so" eval 'one_line_matching "9 points in an array of 4 tasks \(Slurm.s MaxArraySize 5\)"'
check "sbatch script: the log path's % escaped" grep -q "^#SBATCH --output='$work/out%%A/slurm.csv.parts'/slurm-%A_%a.out$" job.sh
t0=$(date +%s.%N)
job=$(sbatch --parsable job.sh 2>sbatch.out)
status=$?
check "sbatch: submitted" eval 'status_is 0 || cat sbatch.out'
for _ in $(seq 600); do  # until the array has left the queue (sbatch --wait polls slowly)
    [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
    sleep 0.2
done
check "sbatch: every task ran" eval '[ "$(ls out%A/slurm.csv.parts/point_*.csv | wc -l)" -eq 9 ] || cat out%A/slurm.csv.parts/*.out'
check "sbatch: the tasks' logs in the folder named" eval '[ "$(ls out%A/slurm.csv.parts/slurm-*.out | wc -l)" -eq 4 ]'
echo "array job done after $(echo "$(date +%s.%N) - $t0" | bc) s"
"$gelview" sweep --collect --output 'out%A/slurm.csv' small.ini </dev/null 2>err
status=$?
check "collect: exit 0" status_is 0
check "collect: the in-process sweep's CSV" cmp small.csv 'out%A/slurm.csv'

# the shipped 1024-point map where scontrol cannot say: Slurm's default MaxArraySize, 1001
mkdir noslurm && printf '#!/bin/sh\nexit 1\n' >noslurm/scontrol && chmod +x noslurm/scontrol
PATH="$work/noslurm:$PATH" "$gelview" sweep --sbatch --output map.csv "$presets/sweeps/regime_phi_r.ini" \
    </dev/null >map.sh 2>err
status=$?
check "1024 points, default MaxArraySize: an array of 1000 tasks covering every point" eval \
    'status_is 0 && grep -q "^#SBATCH --array=1-1000$" map.sh && [ "$(grep -c " sweep --point " map.sh)" -eq 1024 ] && bash -n map.sh'
check "1024 points: says so" one_line_matching "1024 points in an array of 1000 tasks"

echo "$failures of $checks checks failed"
[ "$failures" -eq 0 ]
