import sys, time
sys.path.insert(0, sys.argv[1])
import taichi_slosh as ts
from taichi_slosh.settings import apply_overrides
name = sys.argv[2]; t_end = float(sys.argv[3]); every = float(sys.argv[4])
def val(v):
    for f in (int, float):
        try: return f(v)
        except ValueError: pass
    return {"on": True, "off": False}.get(v, v)
sets = {k: val(v) for k, v in (a.split("=", 1) for a in sys.argv[5:])}
case = ts.load_case(name)
if sets:
    case = apply_overrides(case, settings=sets)
sim = ts.Simulation(case)
t0 = time.perf_counter()
while sim.t < t_end - 1e-9:
    sim.advance_to(min(t_end, sim.t + every))
    st = sim.stats()
    c = st["density_consistency"]
    print(f"t {sim.t:5.2f}  signed {c['signed_mean']:+.3%}  mean {c['mean']:.3%}  p99 {c['p99']:.3%}  com {1000*st['centre_of_mass_drift'][1]:+.2f} mm  steps {sim.steps}  wall {time.perf_counter()-t0:.1f}", flush=True)
