import time
import taichi as ti
ti.init(arch=ti.cpu, offline_cache=False, log_level=ti.WARN)
out = ti.field(float, 4000000)
@ti.kernel
def k3(n: ti.i32, inner: ti.i32):
    for w in range(n):
        s = 0.0
        for j in range(inner):
            s += ti.sin(j * 1e-7 + w)
        out[w] = s
@ti.kernel
def k4(n: ti.i32, inner: ti.i32):
    ti.loop_config(block_dim=1)
    for w in range(n):
        s = 0.0
        for j in range(inner):
            s += ti.sin(j * 1e-7 + w)
        out[w] = s
k3(10, 10); k4(10,10)
for f in (k3, k4):
  for n in [256, 320, 384, 448, 512, 640, 768, 1024]:
    inner = 20000000 // n
    t = time.perf_counter(); c = time.process_time(); f(n, inner); ti.sync()
    print(f.__name__, n, "wall %.3f cpu %.3f" % (time.perf_counter() - t, time.process_time() - c))
