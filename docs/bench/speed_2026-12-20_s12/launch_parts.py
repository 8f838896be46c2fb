import time, numpy as np, taichi as ti
ti.init(arch=ti.cpu, default_fp=ti.f64, log_level=ti.WARN)
f = ti.field(float, 3000)
@ti.kernel
def par(dt: float):
    for i in range(3000):
        f[i] += dt
@ti.kernel
def nd(dt: float, report: ti.types.ndarray(dtype=ti.f64, ndim=1)):
    report[0] = f[0] + dt
@ti.kernel
def par_nd(dt: float, report: ti.types.ndarray(dtype=ti.f64, ndim=1)):
    for i in range(3000):
        f[i] += dt
    report[0] = f[0]
r = np.zeros(8)
for name, fn, args in (("parallel", par, (0.1,)), ("ndarray serial", nd, (0.1, r)), ("parallel+ndarray", par_nd, (0.1, r))):
    for _ in range(10): fn(*args)
    for rep in range(2):
        t0 = time.perf_counter()
        for _ in range(2000): fn(*args)
        print(name, round(1e6 * (time.perf_counter() - t0) / 2000), "us")
