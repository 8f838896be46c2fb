import time, numpy as np, taichi as ti
ti.init(arch=ti.cpu, default_fp=ti.f64, log_level=ti.WARN)
f = ti.field(float, 3000)
st = ti.field(float, 8)
@ti.kernel
def a(dt: float, report: ti.types.ndarray(dtype=ti.f64, ndim=1)):
    for i in range(3000):
        f[i] += dt
    for k in ti.static(range(8)):
        report[k] = f[k]
@ti.kernel
def c(dt: float):
    for i in range(3000):
        f[i] += dt
    for k in ti.static(range(8)):
        st[k] = f[k]
@ti.kernel
def d(dt: float) -> ti.types.vector(8, ti.f64):
    for i in range(3000):
        f[i] += dt
    return ti.Vector([f[k] for k in ti.static(range(8))])
nd = ti.ndarray(ti.f64, 8)
r = np.zeros(8)
def run_a(): a(0.1, r); return r
def run_b(): a(0.1, nd); return nd.to_numpy()
def run_c(): c(0.1); return st.to_numpy()
def run_d(): return d(0.1)
for name, fn in (("numpy arg", run_a), ("ti.ndarray arg + to_numpy", run_b), ("field + to_numpy", run_c), ("returned vector", run_d)):
    for _ in range(10): fn()
    for rep in range(2):
        t0 = time.perf_counter()
        for _ in range(2000): fn()
        print(name, round(1e6 * (time.perf_counter() - t0) / 2000), "us")
