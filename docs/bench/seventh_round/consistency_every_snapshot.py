"""surge_t13 at n particles across: the density consistency at every 0.5 s, worst mean and p99.
    python docs/bench/seventh_round/consistency_every_snapshot.py N [old]   (old: the default before the seventh round)"""
import sys, os
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..")
sys.path[:0] = [ROOT, os.path.join(ROOT, "tools")]
import numpy as np
import taichi_slosh as ts
from accuracy_bench import surge_t13
n = int(sys.argv[1])
case, _ = surge_t13(n)
if len(sys.argv) > 2: case = ts.settings.apply_overrides(case, settings={"wall_dissipation": "full", "bulk_viscosity": 0.0})
sim = ts.Simulation(case)
worst_mean, worst_p99 = 0.0, 0.0
for t in np.arange(0.5, case.numerics.t_end + 1e-9, 0.5):
    sim.advance_to(float(t))
    c = sim.density_consistency()
    worst_mean, worst_p99 = max(worst_mean, c["mean"]), max(worst_p99, c["p99"])
print(f"surge_t13 n={n}: over every 0.5 s snapshot, worst consistency mean {100*worst_mean:.2f}%, worst p99 {100*worst_p99:.2f}%")
