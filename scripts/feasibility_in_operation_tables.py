#!/usr/bin/env python3
"""Tables, plot data and the SQLite database of results/feasibility_in_operation/
from the catch-study runs in OUT/runs/<config>/ (throws.csv, summary.json).
Usage: feasibility_in_operation_tables.py OUT THROWS SEED"""
import csv, json, math, pathlib, sqlite3, statistics, sys

out = pathlib.Path(sys.argv[1])
throws, seed = int(sys.argv[2]), int(sys.argv[3])
CAUSES = ["time", "speed", "torque", "solver", "unposed"]
# (folder, variant): the order of the tables and the plot.
ORDER = []
for objective in ("time", "energy", "time-energy"):
    for scheme in ("midpoint", "safe"):
        ORDER += [(f"{objective}_{scheme}", "shipped"), (f"{objective}_{scheme}_no_fallback", "shipped")]
for scheme in ("midpoint", "safe"):
    ORDER += [(f"time_{scheme}_report_problem", "report problem"),
              (f"time_{scheme}_report_problem_matched", "report problem, matched plant")]


def wilson(k, n, z=1.959963984540054):
    """Wilson 95 % interval of k successes in n (as experiments/catch_statistics.hpp)."""
    if n == 0:
        return (0.0, 1.0)
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, c - h), min(1.0, c + h))


def med(values):
    return statistics.median(values) if values else float("nan")


configs, rows_all = [], []
for name, variant in ORDER:
    folder = out / "runs" / name
    summary = json.loads((folder / "summary.json").read_text())
    with open(folder / "throws.csv") as f:
        rows = [r for r in csv.DictReader(f)]
    ran = [r for r in rows if r["ran"] == "1"]
    lost = [r for r in ran if r["first_failure_cause"]]
    first_causes = {c: sum(r["first_failure_cause"] == c for r in lost) for c in CAUSES}
    failed = {c: sum(int(r["failed_" + c]) for r in ran) for c in CAUSES}
    remaining = [float(r["t_catch"]) - float(r["first_failure_t"]) for r in lost]
    s_first = [float(r["first_failure_s"]) for r in lost]
    lo, hi = wilson(len(lost), len(ran))
    configs.append({
        "config": name, "variant": variant, "objective": summary["objective"], "discretization": summary["discretization"],
        "least_time_fallback": summary["least_time_fallback"], "throws": summary["throws"],
        "catchable": summary["catchable"], "caught": summary["caught"], "runs_with_loss": len(lost),
        "loss_rate": len(lost) / len(ran) if ran else float("nan"), "loss_rate_lower": lo, "loss_rate_upper": hi,
        "solves": sum(int(r["solves"]) for r in ran), "failed_solves": sum(int(r["failed_solves"]) for r in ran),
        **{"failed_" + c: failed[c] for c in CAUSES}, **{"first_" + c: first_causes[c] for c in CAUSES},
        "median_first_loss_s": med(s_first), "median_first_loss_time_left_s": med(remaining),
        "median_first_loss_t_s": med([float(r["first_failure_t"]) for r in lost]),
        "median_first_loss_b_init_excess": med([float(r["first_failure_b_init_excess"]) for r in lost
                                                if r["first_failure_b_init_excess"]]),
        "max_first_loss_b_init_excess": max([float(r["first_failure_b_init_excess"]) for r in lost
                                             if r["first_failure_b_init_excess"]], default=float("nan")),
        "median_t_catch_s": med([float(r["t_catch"]) for r in ran]),
        "fallbacks": json.dumps(summary["fallbacks"], sort_keys=True),
    })
    for r in rows:
        rows_all.append({"config": name, **r})

fields = list(configs[0].keys())
with open(out / "configurations.csv", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=fields)
    w.writeheader()
    w.writerows(configs)
throw_fields = list(rows_all[0].keys())
with open(out / "throws.csv", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=throw_fields)
    w.writeheader()
    w.writerows(rows_all)


def fmt(x, d=3):
    return "-" if isinstance(x, float) and math.isnan(x) else f"{x:.{d}f}"


def pct(x):
    return "-" if math.isnan(x) else f"{100 * x:.2g} %"


lines = [f"Seeded throws: {throws} drawn (seed {seed}), the catchable ones run; fixed catch point; N = 15, Ts = 4 ms.", "",
         "| configuration | fallback | catchable | caught | runs with a loss (Wilson 95 %) | failed / solves | "
         "failed by cause t / v / tau / solver | first loss by cause t / v / tau / solver | median s at first loss | "
         "median T_catch - t at first loss [s] | b_init above max K_0 at first loss, median / max |",
         "|---|---|---:|---:|---|---:|---|---|---:|---:|---:|"]
for c in configs:
    lines.append(
        f"| {c['objective']}, {c['discretization']}, {c['variant']} | {'yes' if c['least_time_fallback'] else 'no'} | {c['catchable']} | "
        f"{c['caught']} | {c['runs_with_loss']} ({fmt(c['loss_rate_lower'], 2)}-{fmt(c['loss_rate_upper'], 2)}) | "
        f"{c['failed_solves']} / {c['solves']} | "
        + " / ".join(str(c["failed_" + k]) for k in CAUSES[:4]) + " | "
        + " / ".join(str(c["first_" + k]) for k in CAUSES[:4]) + " | "
        f"{fmt(c['median_first_loss_s'])} | {fmt(c['median_first_loss_time_left_s'])} | "
        f"{pct(c['median_first_loss_b_init_excess'])} / {pct(c['max_first_loss_b_init_excess'])} |")
unposed = sum(c["failed_unposed"] for c in configs)
lines += ["", f"Solves whose problem could not be built (unposed): {unposed}."]
(out / "configurations.md").write_text("\n".join(lines) + "\n")

# Plot data: the runs with a loss by first cause per configuration, and
# (s, time left) at every first loss.
with open(out / "first_loss_causes.dat", "w") as f:
    f.write("# index configuration time speed torque solver\n")
    for i, c in enumerate(configs):
        f.write(f"{i} {c['config']} " + " ".join(str(c["first_" + k]) for k in CAUSES[:4]) + "\n")
with open(out / "first_loss_points.dat", "w") as f:
    # group: 0 shipped time-optimal, 1 shipped energy / time-energy, 2 the
    # report's problem, 3 the same with a matched plant (fallback-on runs).
    f.write("# group configuration s_first time_left_s cause\n")
    for name, variant in ORDER:
        if name.endswith("_no_fallback"):
            continue
        group = {"report problem": 2, "report problem, matched plant": 3}.get(variant, 0 if name.startswith("time_") else 1)
        for r in rows_all:
            if r["config"] == name and r["first_failure_cause"]:
                left = float(r["t_catch"]) - float(r["first_failure_t"])
                f.write(f"{group} {name} {r['first_failure_s']} {left:.6f} {r['first_failure_cause']}\n")

# The database: one table per CSV (a catch study is not a sweep of cells, so
# the results store's cell schema does not hold it).
db = out / "results.sqlite"
db.unlink(missing_ok=True)
con = sqlite3.connect(db)
for table, fieldnames, data in (("configurations", fields, configs), ("throws", throw_fields, rows_all)):
    cols = ", ".join(f'"{k}"' for k in fieldnames)
    con.execute(f"CREATE TABLE {table} ({cols})")
    con.executemany(f"INSERT INTO {table} VALUES ({', '.join('?' for _ in fieldnames)})",
                    [[d[k] for k in fieldnames] for d in data])
con.commit()
con.close()
print((out / "configurations.md").read_text())
