#!/usr/bin/env bash
# The README's sweep, shard, merge, export and status lines (its Commands
# block, every line starting `$B sweep`, `$B merge` or `$B export`) run as
# written, in order, from a temporary copy of experiments/, robots/ and
# results/grid_size (some lines write into results/), with B set to the
# built program and /tmp/ in the lines pointing at a scratch folder (the
# lines are otherwise untouched). Then their outputs are checked.
#   test_readme_sweep.sh CATCHOPT SOURCE_DIR
set -euo pipefail
catchopt=$1
source_dir=$2

work=$(mktemp -d /tmp/catchopt-readme-test.XXXXXX)
trap 'status=$?; [ $status -eq 0 ] && rm -rf "$work" || echo "test_readme_sweep: files kept in $work" >&2' EXIT
mkdir -p "$work/tree/results" "$work/tmp"
cp -r "$source_dir/experiments" "$source_dir/robots" "$work/tree/"
cp -r "$source_dir/results/grid_size" "$work/tree/results/"
cd "$work/tree"

lines=$(sed -n '/^## Commands/,/^```$/p' "$source_dir/README.md" | grep -E '^\$B (sweep|merge|export) ' | sed "s#/tmp/#$work/tmp/#g")
[ "$(printf '%s\n' "$lines" | wc -l)" -ge 6 ] || { echo "test_readme_sweep: the README's sweep lines are gone" >&2; exit 1; }
schema=$(python3 -c "import sqlite3,sys; print(sqlite3.connect(sys.argv[1]).execute(\"SELECT value FROM meta WHERE key='schema_version'\").fetchone()[0])" results/grid_size/results.sqlite)
export B=$catchopt
while IFS= read -r line; do
  echo "+ $line"
  set +e
  bash -c "$line" > "$work/out.txt" 2> "$work/err.txt"
  status=$?
  set -e
  if [[ $line == *"grid_size.yaml --jobs 2 --resume"* && $schema != 2 ]]; then
    # results/grid_size was made by an older schema: resuming must refuse in one line, not mix.
    [ $status -eq 2 ] && grep -q "schema $schema, this program reads 2" "$work/err.txt" && [ "$(wc -l < "$work/err.txt")" -eq 1 ] ||
      { cat "$work/err.txt" >&2; echo "test_readme_sweep: resuming an old-schema database was not refused in one line" >&2; exit 1; }
    echo "  (refused as it must be: results/grid_size is schema $schema until it is re-run)"
    continue
  fi
  [ $status -eq 0 ] || { cat "$work/err.txt" >&2; echo "test_readme_sweep: exit $status: $line" >&2; exit 1; }
  last_out=$work/out.txt
  case $line in
    *"export "*) cp "$work/out.txt" "$work/export.json" ;;
    *"--status "*) cp "$work/out.txt" "$work/status.txt" ;;
    *"--slurm"*) cp "$work/out.txt" "$work/slurm.txt" ;;
  esac
done <<< "$lines"
: "${last_out:?}"

python3 - "$work" <<'PY'
import csv, json, sqlite3, sys
work = sys.argv[1]
merged = sqlite3.connect(f"file:{work}/tmp/example/results.sqlite?mode=ro", uri=True)
count = merged.execute("SELECT COUNT(*) FROM cells").fetchone()[0]
assert count == 8, f"merged database: {count} cells, expected the example's 8"
rows = list(csv.DictReader(open(f"{work}/tmp/example/results.csv")))
assert [int(r["cell_index"]) for r in rows] == list(range(8)), [r["cell_index"] for r in rows]
exported = json.load(open(f"{work}/export.json"))
assert exported and all(r["parameters"]["solver"] == "ipopt" for r in exported), exported
assert [r["cell_index"] for r in exported] == sorted(r["cell_index"] for r in exported)
status = open(f"{work}/status.txt").read()
assert "missing: 0" in status and "cells:   8" in status, status
slurm = open(f"{work}/slurm.txt").read()
assert "#SBATCH --array=1-64" in slurm and "afterany" in slurm, slurm[:400]
print(f"test_readme_sweep: README lines ran; merged 8 cells, export of {len(exported)} ipopt cells in order, status complete")
PY
