# One thread, Taichi kernel profiler: the min / avg time of each of the step's loops over 40 steps
# (ROOT=checkout python phases.py N [key=value ...]); kernel_6 is the first pass, kernel_10 the momentum.
import os, sys
sys.path.insert(0, os.environ.get("ROOT", "/work/main")); sys.path.insert(0, os.path.join(os.environ.get("ROOT", "/work/main"), "tools"))
import taichi as ti
n = int(sys.argv[1]) if len(sys.argv) > 1 else 20000
kw = dict(a.split("=") for a in sys.argv[2:])
for k,v in list(kw.items()):
    try: kw[k]=float(v)
    except ValueError: kw[k] = {"true":True,"false":False}.get(v,v)
ti.init(arch=ti.cpu, default_fp=ti.f64, offline_cache=True, log_level=ti.WARN, cfg_optimization=False,
        cpu_max_num_threads=1, kernel_profiler=True)
from taichi_slosh import runtime
runtime._config["current"] = ("f64", "cpu")
runtime._memoise_front_end()
import taichi_slosh as ts
from speed_bench import tank
sim = ts.Simulation(tank(n, moving=True, **kw))
for _ in range(5): sim.step()
ti.profiler.clear_kernel_profiler_info()
for _ in range(40): sim.step()
ti.profiler.print_kernel_profiler_info()
print("phases:", [ (p.body.__name__ if hasattr(p.body,'__name__') else p.body, p.count) for p in sim.solver.phases])
