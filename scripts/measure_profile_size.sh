#!/usr/bin/env bash
# Database growth per cell from stored profiles at N = 50 (docs/database.md):
# one 20-cell sweep of the reference scenario (time-optimal, reachability and
# Ipopt, T_catch 0.5 ... 1.0 s, no oracle) run three times, with store:
# summary, profiles and trajectory, and the sizes compared.
#   scripts/measure_profile_size.sh [BUILD_DIR]
set -euo pipefail
catchopt=$(realpath "${1:-build}/cli/catchopt")
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d /tmp/catchopt-profile-size.XXXXXX)
trap 'rm -rf "$work"' EXIT
for store in summary profiles trajectory; do
  cat > "$work/$store.yaml" <<YAML
sweep:
  scenario: $root/experiments/reference.yaml
  parameters:
    objective: [time]
    solver: [reachability, ipopt]
    N: [50]
    t_catch: {linspace: [0.5, 1.0, 10]}
  store: $store
YAML
  "$catchopt" sweep "$work/$store.yaml" --out "$work/$store" --jobs 2 --no-oracle --progress none > /dev/null
done
python3 - "$work" <<'PY'
import os, sqlite3, sys, zlib
work = sys.argv[1]
size = {s: os.path.getsize(f"{work}/{s}/results.sqlite") for s in ("summary", "profiles", "trajectory")}
for store in ("profiles", "trajectory"):
    db = sqlite3.connect(f"{work}/{store}/results.sqlite")
    cells = db.execute("SELECT COUNT(*) FROM cells").fetchone()[0]
    with_profiles = db.execute("SELECT COUNT(DISTINCT cell_key) FROM profiles").fetchone()[0]
    raw = db.execute("SELECT SUM(rows * cols * 8) FROM profiles").fetchone()[0]
    blob = db.execute("SELECT SUM(LENGTH(data)) FROM profiles").fetchone()[0]
    zipped = db.execute("SELECT COUNT(*) FROM profiles WHERE encoding = 'zlib-f64le'").fetchone()[0]
    arrays = db.execute("SELECT COUNT(*) FROM profiles").fetchone()[0]
    samples = db.execute("SELECT AVG(cols) FROM profiles WHERE name = 'trajectory.t'").fetchone()[0]
    print(f"store: {store}: {cells} cells ({with_profiles} with arrays); float64 {raw / with_profiles:.0f} B per cell, "
          f"stored {blob / with_profiles:.0f} B per cell ({zipped} of {arrays} arrays compressed); "
          f"file {size[store]} B against {size['summary']} B for store: summary = "
          f"{(size[store] - size['summary']) / cells:.0f} B more per cell"
          + (f"; {samples:.0f} samples per trajectory on average" if samples else ""))
print(f"store: summary: {size['summary'] / 20:.0f} B per cell (file / cells)")
PY
