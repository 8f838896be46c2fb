import sys; sys.path.insert(0, "/work/main"); sys.path.insert(0, "/work/main/tools")
import numpy as np, taichi_slosh as ts
import accuracy_bench as ab
n = int(sys.argv[1]); corr = sys.argv[2]
case, _ = ab.PROBLEMS["still_water"](n)
case = ts.apply_overrides(case, settings={"features.density_gradient_correction": corr})
sim = ts.Simulation(case)
g, H = 9.81, case.fluid_blocks[0].height
for t in (2, 4, 6, 8, 10):
    sim.advance_to(t)
    v = np.linalg.norm(sim.solver.fluid.v.to_numpy(), axis=1); x = sim.solver.fluid.x.to_numpy()
    k = v.argmax()
    print(f"{corr} t {t}: max|v| {v.max()/np.sqrt(g*H):.2e} sqrt(gH) at ({x[k,0]:.3f},{x[k,1]:.3f}); 99th pct {np.percentile(v,99)/np.sqrt(g*H):.2e}; top y {x[:,1].max():.3f}", flush=True)
