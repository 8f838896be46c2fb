# What these VMs give a trivially parallel Taichi kernel on 2 threads: CPU time over wall time
# of one launch, 30 launches each of about 1.3, 12 and 120 ms (no shared data, no barrier)
import time
import numpy as np
import taichi as ti
ti.init(arch=ti.cpu, cpu_max_num_threads=2, offline_cache=True)
a = ti.field(ti.f64, 1024)


@ti.kernel
def work(n: ti.i32):
    for i in range(1024):
        s = 0.0
        for k in range(n):
            s = s * 0.999999 + ti.sin(s + k)
        a[i] = s


work(10)
for n in (200, 2000, 20000):
    ratios, walls = [], []
    for r in range(30):
        c0, t0 = time.process_time(), time.perf_counter()
        work(n)
        w = time.perf_counter() - t0
        ratios.append((time.process_time() - c0) / w)
        walls.append(w)
    ratios = np.array(ratios)
    print(f"launch of {1e3 * np.median(walls):.1f} ms: CPU/wall median {np.median(ratios):.2f}, min {ratios.min():.2f}, "
          f"below 1.8 in {int((ratios < 1.8).sum())} of 30; wall max / median {max(walls) / np.median(walls):.2f}")
