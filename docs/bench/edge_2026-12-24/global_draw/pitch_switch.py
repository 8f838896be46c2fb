import sys, os
sys.path.insert(0, os.environ.get("ROOT", "/work/main"))
import numpy as np, taichi_slosh as ts
sets = {k: ts.settings.parse_value(v) for k, v in (a.split("=") for a in sys.argv[1:])}
case = ts.apply_overrides(ts.load_case("pitch"), settings=dict(sets, t_end=6.0, snapshot_interval=0.0))
sim = ts.Simulation(case); out = []
for t in (2.0, 4.0, 6.0):
    sim.advance_to(t); err, full = sim.diagnostics.density_consistency(); out.append(100 * np.mean(err[full]))
print(sets, "signed mean consistency at 2/4/6 s: " + " / ".join(f"{v:+.2f}%" for v in out), "lost", sim.stats().get("lost", "?"), flush=True)
