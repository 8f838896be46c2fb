"""The thirty-first round's table: `improved` with each reading of the paper's two gaps, from the
accuracy bench's CSVs beside this script (python table.py > table.md)."""
import csv
import math
import pathlib

HERE = pathlib.Path(__file__).parent
RUNS = [("as printed (the last `improved`)", "paper_as_printed.csv", "improved"),
        ("walls at rest in the continuity", "paper_as_printed.csv", "imp_rest"),
        ("KGC in the momentum only", "kgc_momentum_only.csv", "improved"),
        ("both (`improved` now)", "kgc_momentum_only.csv", "imp_rest"),
        ("both, and the midpoint continuity", "midpoint.csv", "rest_mid")]
COLUMNS = {"surge_t13": [("RMS against linear", "error", 1), ("consistency p99", "consistency_p99", 100),
                         ("centre of mass, net of the waves (dx)", "centre_drift_net_dx", 1)],
           "still_water": [("bottom error %", "error", 100), ("noise %", "noise", 100), ("largest speed", "max_speed", 1),
                           ("consistency p99 %", "consistency_p99", 100)],
           "free_mode": [("period error %", "period_error", 100), ("nu_num", "nu_num", 1)],
           "pitch_4deg": [("worst amplitude error %", "error", 100), ("P1 / P2 residual %", ("P1_residual", "P2_residual"), 100),
                          ("P1 / P2 mean error %", ("P1_mean_error", "P2_mean_error"), 100)]}


def rows(name, preset):
    return [r for r in csv.DictReader(open(HERE / name)) if r["preset"] == preset]


def cell(r, key, scale):
    keys = key if isinstance(key, tuple) else (key,)
    return " / ".join(f"{float(r[k]) * scale:.3g}" if r[k] and not math.isnan(float(r[k])) else "-" for k in keys)


for problem, columns in COLUMNS.items():
    print(f"\n{problem}, n = 15 / 20 / 30 (wall time of each run in s)\n")
    print("| variant | " + " | ".join(c[0] for c in columns) + " | wall |")
    print("|---" * (len(columns) + 2) + "|")
    for label, name, preset in RUNS:
        rs = sorted((r for r in rows(name, preset) if r["problem"] == problem), key=lambda r: int(r["n_depth"]))
        if not rs:
            continue
        line = [";  ".join(cell(r, key, scale) for r in rs) for _, key, scale in columns]
        wall = " / ".join(f"{float(r['wall_time_s']):.0f}" for r in rs)
        print(f"| {label} | " + " | ".join(line) + f" | {wall} |")
