"""Every accuracy metric of one session's runs against an earlier one's, side by side:
python speed_2026-12-22_s15/compare_accuracy.py [BEFORE AFTER] (from docs/bench; BEFORE and AFTER
are the folders whose accuracy/accuracy.csv to compare, by default this session's against the
fourteenth's)."""
import csv
import sys

METRICS = ["steps", "error", "period_error", "nu_num", "consistency_p99", "centre_drift_net_dx", "noise",
           "P1_amplitude_error", "P2_amplitude_error", "P1_mean_error", "P2_mean_error", "P1_residual",
           "P2_residual", "wave_energy_kept"]


def load(path):
    return {(r["problem"], r["n_depth"]): r for r in csv.DictReader(open(path))}


earlier, later = sys.argv[1:3] if len(sys.argv) > 2 else ("speed_2026-12-22_s14", "speed_2026-12-22_s15")
before = load(f"{earlier}/accuracy/accuracy.csv")
after = load(f"{later}/accuracy/accuracy.csv")
worst = 0.0
for key, b in after.items():
    a = before[key]
    cells = []
    for m in METRICS:
        if a.get(m) and b.get(m):
            x, y = float(a[m]), float(b[m])
            rel = abs(y - x) / max(abs(x), 1e-300)
            if m not in ("steps",):
                worst = max(worst, rel if abs(x) > 1e-6 else 0.0)
            cells.append(f"{m} {x:.4g} -> {y:.4g}")
    print(f"{key[0]} n={key[1]}: " + "; ".join(cells)
          + f"; wall {float(a['wall_time_s']):.1f} -> {float(b['wall_time_s']):.1f} s")
print(f"largest relative change of a metric (of those above 1e-6): {worst:.2e}")
