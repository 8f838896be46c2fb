# The cost of a launch (on 12c52c9, whose Solver.advance took one step): time of solver.advance at N particles (python two_steps.py N; THREADS=1 for
# one thread). The "twice" rows ran a tree with the line `self.loop.run(self.phases, args)` of
# Solver.advance written twice (an experiment only: the two steps share dt and frame).
import os, sys, time
ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
sys.path.insert(0, ROOT); sys.path.insert(0, os.path.join(ROOT, "tools"))
import taichi as ti
ti.init(arch=ti.cpu, default_fp=ti.f64, offline_cache=True, log_level=ti.WARN, cfg_optimization=False,
        cpu_max_num_threads=int(os.environ.get("THREADS", "2")))
from taichi_slosh import runtime
runtime._config["current"] = ("f64", "cpu"); runtime._memoise_front_end()
import taichi_slosh as ts
from speed_bench import tank
from taichi_slosh.solver.frame import frame_at
n = int(sys.argv[1])
sim = ts.Simulation(tank(n, moving=True))
for _ in range(10): sim.step()
args = frame_at(sim.case, sim.t)
for rep in range(4):
    c0, t0 = time.process_time(), time.perf_counter()
    for _ in range(200): sim.solver.advance(sim.dt, *args, 0, sim._status_vector)
    t1, c1 = time.perf_counter(), time.process_time()
    print(f"launch {1e3*(t1-t0)/200:.3f} ms, CPU/wall {(c1-c0)/(t1-t0):.2f}")
