#!/usr/bin/env bash
# A 40-cell sweep as a 4-task Slurm job array plus its merge job, on a real
# one-node Slurm started for the test (scripts/slurm_local.sh), must give
# the database of an unsharded local run, cell by cell (same keys, indices,
# statuses and results, timings aside). Then a second submission whose task
# 3 fails: the merge job (afterany) still runs, merges shards 1, 2 and 4,
# names shard 3 and fails; re-running task 3 and the merge gives the whole
# sweep again.
#   test_slurm_sweep.sh CATCHOPT SOURCE_DIR
# Exit 77 (skipped) only when CATCHOPT_SKIP_SLURM=1; without root it fails,
# saying why.
set -euo pipefail
catchopt=$1
source_dir=$2

if [ "${CATCHOPT_SKIP_SLURM:-0}" = 1 ]; then
  echo "test_slurm_sweep: skipped (CATCHOPT_SKIP_SLURM=1)"
  exit 77
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "test_slurm_sweep: needs root to start munged, slurmctld and slurmd (set CATCHOPT_SKIP_SLURM=1 to skip)" >&2
  exit 1
fi

work=$(mktemp -d /tmp/catchopt-slurm-test.XXXXXX)
chmod 755 "$work"  # munged runs as the munge user
export CATCHOPT_SLURM_DIR=$work/cluster-state
# A port of its own, so a cluster a person started is left alone.
export CATCHOPT_SLURM_PORT=$((17000 + $$ % 1000 * 2))
cleanup() {
  cd /
  "$source_dir/scripts/slurm_local.sh" stop || true
  [ "${keep_work:-0}" = 1 ] || rm -rf "$work"
}
trap 'status=$?; [ $status -eq 0 ] || { keep_work=1; echo "test_slurm_sweep: files kept in $work" >&2; }; cleanup' EXIT
environment=$("$source_dir/scripts/slurm_local.sh" start)
eval "$environment"

cat > "$work/sweep.yaml" <<YAML
sweep:
  scenario: $source_dir/experiments/reference.yaml
  parameters:
    objective: [time]
    solver: [reachability, ipopt]
    N: {range: [10, 48, 2]}
YAML

cd "$work"
"$catchopt" sweep sweep.yaml --out local --jobs 2 --no-oracle --progress none > local.log
"$catchopt" sweep sweep.yaml --out cluster --slurm --array 4 --cpus-per-task 1 --time 00:10:00 --no-oracle | tee submit.log
ids=$(sed -n 's/^submitted array job \([0-9]*\) .* merge job \([0-9]*\) .*/\1,\2/p' submit.log)
[ -n "$ids" ] || { echo "test_slurm_sweep: no job ids in the submission output" >&2; exit 1; }
for _ in $(seq 600); do
  [ -z "$(squeue -h -j "$ids" 2>/dev/null)" ] && break
  sleep 0.5
done
[ -z "$(squeue -h -j "$ids" 2>/dev/null)" ] || { squeue; echo "test_slurm_sweep: jobs still queued after 300 s" >&2; exit 1; }
for i in 1 2 3 4; do
  [ -f "cluster/shard-$i/results.sqlite" ] || { cat cluster/slurm/shard-$i.log >&2 || true; echo "test_slurm_sweep: shard $i has no database" >&2; exit 1; }
done
[ -f cluster/results.sqlite ] || { cat cluster/slurm/merge.log >&2 || true; echo "test_slurm_sweep: the merge job wrote no database" >&2; exit 1; }

compare() {
python3 - "$1" "$2" "$3" <<'PY'
import json, sqlite3, sys

def timeless(value):
    if isinstance(value, dict):
        return {k: timeless(v) for k, v in value.items() if not (k.endswith("_ms") or k.endswith("_s_wall"))}
    if isinstance(value, list):
        return [timeless(v) for v in value]
    return value

def cells(path):
    db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    rows = db.execute("SELECT cell_key, cell_index, status, failure, result FROM cells WHERE in_spec = 1").fetchall()
    return {key: (index, status, failure, timeless(json.loads(result))) for key, index, status, failure, result in rows}

local, merged = cells(sys.argv[1]), cells(sys.argv[2])
assert len(local) == 40, f"local run: {len(local)} cells, expected 40"
assert set(local) == set(merged), f"cells only local: {len(set(local) - set(merged))}, only merged: {len(set(merged) - set(local))}"
differ = [key for key in local if local[key] != merged[key]]
assert not differ, f"{len(differ)} cells differ, e.g. {local[differ[0]]} vs {merged[differ[0]]}"
per_shard = [len(cells(f"{sys.argv[3]}/shard-{i}/results.sqlite")) for i in range(1, 5)]
assert per_shard == [10, 10, 10, 10], f"cells per shard: {per_shard}"
print(f"test_slurm_sweep: 40 cells, 4 shards of 10, merged equals the local run cell by cell")
PY
}
compare local/results.sqlite cluster/results.sqlite cluster

wait_for() {
  for _ in $(seq 600); do
    [ -z "$(squeue -h -j "$1" 2>/dev/null)" ] && return 0
    sleep 0.5
  done
  squeue; echo "test_slurm_sweep: jobs $1 still queued after 300 s" >&2; exit 1
}
# A file where task 3's folder should be: its sweep fails before storing a cell.
mkdir -p failing && : > failing/shard-3
"$catchopt" sweep sweep.yaml --out failing --slurm --array 4 --cpus-per-task 1 --time 00:10:00 --no-oracle | tee submit2.log
ids=$(sed -n 's/^submitted array job \([0-9]*\) .* merge job \([0-9]*\) .*/\1,\2/p' submit2.log)
[ -n "$ids" ] || { echo "test_slurm_sweep: no job ids in the second submission" >&2; exit 1; }
wait_for "$ids"
[ -f failing/results.sqlite ] || { cat failing/slurm/merge.log >&2; echo "test_slurm_sweep: afterany merge did not run" >&2; exit 1; }
grep -q "shards without a database (task failed before storing a cell): 3" failing/slurm/merge.log ||
  { cat failing/slurm/merge.log >&2; echo "test_slurm_sweep: the merge log does not name shard 3" >&2; exit 1; }
grep -q "merged without shards 3/4" failing/slurm/merge.log ||
  { cat failing/slurm/merge.log >&2; echo "test_slurm_sweep: merge did not warn about 3/4" >&2; exit 1; }
merged=$(python3 -c "import sqlite3,sys; print(sqlite3.connect(sys.argv[1]).execute('SELECT COUNT(*) FROM cells').fetchone()[0])" failing/results.sqlite)
[ "$merged" = 30 ] || { echo "test_slurm_sweep: partial merge holds $merged cells, expected 30" >&2; exit 1; }
rm failing/shard-3
sbatch --wait --array=3 failing/slurm/array.sbatch > /dev/null
sbatch --wait failing/slurm/merge.sbatch > /dev/null || { cat failing/slurm/merge.log >&2; echo "test_slurm_sweep: merge after the re-run failed" >&2; exit 1; }
compare local/results.sqlite failing/results.sqlite failing
echo "test_slurm_sweep: a failed task: the afterany merge named shard 3, merged 30 cells; re-run and merge gave all 40"
