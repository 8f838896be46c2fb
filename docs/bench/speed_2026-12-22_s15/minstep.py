# one thread: the minimum over blocks of the time per step (ROOT=tree python minstep.py N BLOCKS STEPS_PER_BLOCK)
import os, sys, time
sys.path.insert(0, os.environ["ROOT"]); sys.path.insert(0, os.path.join(os.environ["ROOT"], "tools"))
import taichi as ti
ti.init(arch=ti.cpu, default_fp=ti.f64, offline_cache=True, log_level=ti.WARN, cfg_optimization=False,
        cpu_max_num_threads=int(os.environ.get("THREADS", "1")), offline_cache_max_size_of_files=1 << 30)
from taichi_slosh import runtime
runtime._config["current"] = ("f64", "cpu"); runtime._memoise_front_end()
import taichi_slosh as ts
from speed_bench import tank
n, blocks, per = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
sim = ts.Simulation(tank(n, moving=True))
for _ in range(5): sim.step()
best = 1e9
for b in range(blocks):
    t = time.perf_counter()
    for _ in range(per): sim.step()
    best = min(best, (time.perf_counter() - t) / per)
print(f"{best*1e3:.3f}")
