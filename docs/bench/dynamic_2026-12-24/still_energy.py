import sys, json; sys.path.insert(0, sys.argv[1]); sys.path.insert(0, sys.argv[1] + "/tools")
import numpy as np, taichi_slosh as ts
import accuracy_bench as ab
n = int(sys.argv[2]); extra = {k: json.loads(v) if v in ("true", "false") or v[0] in "0123456789-" else v for k, v in (a.split("=", 1) for a in sys.argv[3:])}
case, _ = ab.PROBLEMS["still_water"](n)
case = ts.apply_overrides(case, settings=extra)
sim = ts.Simulation(case)
m = sim.solver.fluid.mass.to_numpy().sum(); g = 9.81; H = case.fluid_blocks[0].height; scale = m * g * H
e0 = sim.energy()
row = []
for t in (0.5, 1, 2, 4, 6, 8, 10):
    sim.advance_to(t); e = sim.energy()
    row.append(f"t{t}: dE {(e['total']-e0['total'])/scale:+.2e} K {e['kinetic']/scale:.1e}")
print(extra, " | ".join(row))
