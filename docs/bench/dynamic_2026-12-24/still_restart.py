import sys; sys.path.insert(0, "/work/main"); sys.path.insert(0, "/work/main/tools")
import numpy as np, taichi_slosh as ts
import accuracy_bench as ab
n = 20
case, _ = ab.PROBLEMS["still_water"](n)
g, H = 9.81, case.fluid_blocks[0].height; U = np.sqrt(g*H)
a = ts.Simulation(case); a.advance_to(10.0)
state = {k: getattr(a.solver.fluid, k).to_numpy() for k in ("x", "v", "rho")}
pid = a.solver.fluid.pid.to_numpy()
for form in ("renormalised", "dynamic"):
    b = ts.Simulation(ts.apply_overrides(case, settings={"features.density_diffusion_form": form}))
    # same particle order as a's (both sort by cell; put a's state in by pid)
    pb = b.solver.fluid.pid.to_numpy(); order = np.argsort(pid)[np.argsort(np.argsort(pb))]
    for k, arr in state.items():
        getattr(b.solver.fluid, k).from_numpy(arr[order])
    b.refresh()
    row = []
    for t in (0.5, 1, 2, 4, 6, 8, 10):
        b.advance_to(t); sp = np.linalg.norm(b.solver.fluid.v.to_numpy(), axis=1)
        row.append(f"{t}: {sp.max()/U:.1e}/{np.sqrt((sp**2).mean())/U:.1e}")
    print(form, "from the default's state at 10 s; max/rms |v| at +t:", " ".join(row), flush=True)
